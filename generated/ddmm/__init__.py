# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:20bf95beb14a1d8648a9c8bdfccc8a1493140acdc2c1322bc653499b55738b59
# content:  sha256:ed491ba0d3b661db0bc278978bb06c47a188f53c6605184eb4943b7784469c0c
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f345e9cc0db2b1e132576a4699118040139f7808569cfb944e1b9478159a8665"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
