# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e6798b9216904f814ecde721d41a9712a5ad639513bc5360a0b28c444c7551c6
# content:  sha256:a03d9134ccd028c9da571a44950b4d66afcbb07651057b42f7aa9f19a58abaa2
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
