# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1589637ad1e5b5b41c01dbfbe7d3e9db35d777a259c79202bd93c4aed562843d
# content:  sha256:0d466479481b134f5fe1cfffdc36ec275d14d853495c4b6ad0d8557a6a4730a5
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "912ec0a6d6dfac5dd127c057a6cde4b696731e71319d6e721feb7cd2c6f74b1f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
