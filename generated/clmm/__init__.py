# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e52c91d25f203d3663dd318f004145846ae9106e1550e38f9dd2001cbcc952ed
# content:  sha256:21f02f4ce71ac35683a3b93d829a7fefc3429b4c9ae7a4de8f6ebc7aa7cc1c9b
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "fa58ea47065f4ac09fa66574ec6cb86f23203e2698d20fbbbee998d321b13e2a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
