# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:fbdd1fe94701792faead35353b84860b2a4c7fc1dd48a1d2e63f176f10df07b5
# content:  sha256:477a9cb9d1d3c75d97748ce8583f6ddc7ecaf532203a131ba1669e06ff78c3b3
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "47f7708590fed50f1c6467315a4f1d7d9d9ee4fc41632e08d9254893e02e57bb"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
