# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a824618cbff53e54c8d207aacef7eb48ffc0f5e724db86412949e0686ecb7435
# content:  sha256:e1d76ea688058e81554e88d20d53c747fac0c0ebf8cc49cbe07832a32f500519
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "307daa282001ace8d7ea3ccb261a13af57d9febef5a7a1f5bf7a859be442f3e8"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
