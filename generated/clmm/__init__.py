# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8072f3941fcf24b007a9e58b0a11bb4ee08ee84c231854fbcb25f817d38d2115
# content:  sha256:f27e659a68edc6fc3d6f3d1c735a6c57bd74edb885cc7039fbdc96714efb348a
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0207b0c0d11d6875efcd62c8c6c78125b9296bf2f325fc0e48d934e831f6450c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
