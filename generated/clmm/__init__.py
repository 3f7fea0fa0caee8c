# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:fb667946caa8eb0bdd4ca19df2fc53abe7e585a6faf4ad569bb286062fdce19f
# content:  sha256:4df83868bb582a772bf052b38faf5a471d7a3bde3a77cbee735c252886eb37a9
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e8c2468bc29bbc4b3fae206a289b4d0c6299facb20a399f39f5ad0cd5c4c8c7d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
