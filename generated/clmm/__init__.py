# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:25624b8de49a6b28e991ac18bbf06e224a4a68da9b1ddc0daa4d61de726a2a7c
# content:  sha256:55ac21dde1b78c013c218dd5d6a9db55d4b58cfbccff379fa0de7fc916348b18
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "fe3addb3666d1202d9e3cba699b027eaad55432b33a808c80ea0f9769538fcc0"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
