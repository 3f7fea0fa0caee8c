# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5d6549aaa19228232b70307a2b42d46802954ae54e254b97a20ae08b3833dabf
# content:  sha256:c44bef4dce14df51f135f5d56521f30d7b55202ab0796621eb88570aaaa3f52c
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "8a434db1344fb452ca633e21dee0c8ff0b40f4503d91eb5c242e32e7b31a29e0"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
