# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:cf703bfafd4943d2b0ba7a4ef1a195336e4495526e5bdc4d61bc723ec0a6f722
# content:  sha256:24f56dc7c896200ef339bfe7a5219139c4144e2025f69efcf265e8f023348137
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e7d4d6ada6cfdf301fff3f6eb7ea5f394a5b36e697407b19da8aa58a7f7fbd25"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
