# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ac9f26db30861e578ea63805095202aa48a49a739d4c3e11224ffe9a1892f7cb
# content:  sha256:6d212e1ff51736321a6e75a61124a4e3d548c03f606ea974854a7fea1cf835b2
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "83b915d61e167eb3f39c18a2aaa24a5b9248849e33d5d8cb98cb2d368858c0de"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
