# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:428076138dc8ac200abe34bdcd9bfac134a4be17cd2e366cf8839fff6565b02b
# content:  sha256:cf9962529d5034dbe7115d18d7998f6fca63746e7f712f2e63d131c5013de340
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "287aca9c58758578f7717d3363490cdb4cd2dbdbef5696293693dbb888c53077"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
