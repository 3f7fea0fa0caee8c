# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6b2767e576bc56d8ebe141934a6bb6260fb4ab666cbd729c29b971256d431447
# content:  sha256:6ac78cdb2b5467c5ffbab03b5460e9c7343f7a59147283526b394369879d8723
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "769ecb5df14b43bce0f3632297477ff47c9c1dc51daf982d4e411728e088636b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
