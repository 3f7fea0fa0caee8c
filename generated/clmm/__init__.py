# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5f3035eddaf4a87b64a1fae0348446fe7cef7e9f5d1c050c03b84ce1644b3b60
# content:  sha256:d8d59303bb13447eaf1eb236c84bbb143a2389fe158b04847cac4566b97f156d
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c2fad06ad7cb0c7eb103e6f48b67d042c9cb4646f3cbdd339c9f7c0e18bf2374"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
