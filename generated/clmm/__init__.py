# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:31f442d7da671586ca65246f6567bdf0b68c075bbabeed344b0aafc5e5990861
# content:  sha256:c418056bf4f4d91cf262026f99a9d8ccbca5ebdcffb669c51e83cdf61d215412
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5b74a07da1904e9fffdb776b01668d8de95165a847a62bd06100b53caa6c4b75"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
