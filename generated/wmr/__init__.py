# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b4afbd06019ad7e844ba59c22f450523edd874aa1707d082228754bf391896e3
# content:  sha256:b6d3879d3522346b2fc6d5d9858cb7159e855bdeb4ed3dc2443d780f7495d184
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e30e33f46b522d76dc52422aa35788c95f3ea5adca7e6006e31055b663998c01"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
