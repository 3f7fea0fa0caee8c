# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:69c0ca04ebd5baaab0318143ff7b527309e3b4862455773e11b3bb339cb6533b
# content:  sha256:4c8c37ea1f90af9477c2a34d207fd84cc659786c2a7d35c5799001ad25a10c24
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "fd52f23ffb136187bfcca41ac1d1234528a7ea900ddde942fe3b26681905bc8a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
