# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7a916d08ad9ec4e13c50178d818ee014e0958be0070a5309458e6acdcb49411c
# content:  sha256:93ddc36bb8d11465d3d50136df9e4bc8157fd2a0e53f2d6b0dcb26e5ad452b71
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "8c2331ae39e968618cc0b3e6ea5fa920556f492e3d8b261144200775b111d401"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
