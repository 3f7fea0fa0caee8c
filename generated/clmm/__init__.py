# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1cd35b2588757f1d5ba3f3cc81ae6e3f6b2d6770bf1a7078d6f686f6f16a330f
# content:  sha256:94b4b7abb2150a19e94a038839523c6db555057f3383e4819c18b5e94e24cc4b
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "3a04fa3de50ee96329b7f123f6c0aa64e22981d6e07657b6a25cb2116b15086e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
