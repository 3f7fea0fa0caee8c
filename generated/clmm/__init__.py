# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5e13c79810770b452eba877dfb90795136da33f9ef6cba62ed3013217214e8b6
# content:  sha256:45cefafb891ef6d49de93711c5300917cee199c3c12d74b2d788eb70c0ca0bbb
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "bbe09db6990a1c5a4bc0e67b4bb29a3d8ad7fa69b84bb2f5baf49a4c857199d3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
