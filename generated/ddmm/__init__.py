# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:be12611965ffb0cda4b07d1431451e1f737f81407eb916b461d8a41149d607d5
# content:  sha256:a16379b429b48d3514dcd646204e7cfeea2af09f70ed4e95a7954966162589cc
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1f9be6e72c3f93d986297d8a9a2d9d8f49a565b6c39699c29177f8d4c68b3217"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
