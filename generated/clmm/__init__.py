# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a2216317580b4e7be95e8157ca312c2795ebf0f672b86a4807609a40aec29260
# content:  sha256:637273a6bea6a2133c80cb348f29d6a39bd2230ea415c84c19aa76ac12fc4d74
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f277ed9b9b9d21e98314eac0e4a5b0623742e32ffe5f1f3d1765438ff198eb2f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
