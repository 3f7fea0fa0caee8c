# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:836e02c3d5ee35ecc29f6676c7f596157440df09d1bb43ab6528ecd76811b145
# content:  sha256:b0a66f84d2c6b143c71a10d18fc330adf95208640162164c3a899c0c07a5fdbc
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "450da8bd38dc4c21759e274166edde0bb7a5da28f19c9a1dd25f3ab2092c654b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
