# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c13b6e7c3e86cca53e52a752e70b77d435ab3ce3aaebca7537652c7e833053c6
# content:  sha256:e35060e43dc01ea4dfa6ba873d2f2b36ff99d5dcd8d1da501e0877146cf198a6
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4ccc5b5ef72b8de93dff0c837b25e26cf6ac811fd8113b824840438295498a7e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
