# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:314265722738aad7553e56f44534575fd64610151eb43127a01f2a97bf822607
# content:  sha256:0106016199f40f4a3e956f6832af953b91a1dcf68a32e85095b4684e1b7abb97
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c82edefcb614198639e2fdec101367da4b25b5d3bef5b61df0b33c8d43ee0072"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
