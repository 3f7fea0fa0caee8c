# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b09c8e4436fe9cbb4e3595884bb68536c6dd1d11b89d05c74bbfed79b02cb271
# content:  sha256:f3127583bbb56c9ae009d99894a8ee695e8f7e3c087794063e15f7b0b477c29b
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f4bff5e14c7439e1e4daa734a1e18d0d1cd7016fcdbbbf1c7cd7cba9fd42199d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
