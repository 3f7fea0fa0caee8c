# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0610232eead903ed625576ddcd20b8fd320861a2b2cb711f964038300dffc409
# content:  sha256:9e3f5bcfdf917f99fd02a350c8ad70be5932fd455303b0baeb1fd9b89c5f6553
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d12b2b86769df118f18625f8b6ece041e069af1ed354642dbd0b687d656ea858"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
