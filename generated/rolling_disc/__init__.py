# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:94621a869dd2933e259abf3d9610b232589a23091135f7a637d98bfbc7986052
# content:  sha256:7616e0ff1c71bf7b26a057a115e7a7f02712ce23b360fcb4d22543cdc6ebe9d5
"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "afd7c135b4bb5a74b0d8af1cac4c98f46a1330318b977edef54c40a09bf4b79b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
