# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e51afc68b215db10e01c862714c2727f64c2083bfa60f550f2cfe9505c2701d3
# content:  sha256:78b2cc323996fc02cdfdbc2b4999627b83d90863d2bf86a55da853be24944c16
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "241b6d8f3b59e89dbd0c277339288d39b58a1cf505679983c32b44c0ea0ea4c3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
