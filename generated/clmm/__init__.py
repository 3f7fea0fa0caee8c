# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f604340363f1cc11c91fd69c63ca6509adc1abefb0c1c42630d4c3c742e21930
# content:  sha256:d7b506e69bebb2ecd688e39c7be9d962704dfd843a5b98d2ce58e4d7119b10f2
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "79c682ab58282e0de50b4ab61e6ed185f6747ecfb1ccf58bbca56e49beb96e90"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
