# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6026035cb551a569c3384f61289720405f104248d8fc220c84d7c034e2ce6686
# content:  sha256:95fdb4b254dcafd7c2e2b825a1d7ff743e1344a1f6866ed025138ea316d9295a
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "67df2daa2c6585d0caf3dcd46b04648623c95a2464f2a616c8fe7e1d02f288d8"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
