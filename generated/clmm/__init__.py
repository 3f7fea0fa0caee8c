# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5c355c10874baac4c2ddd1a2e43779548636bb213b9db3763795e2828020c038
# content:  sha256:d22c673ebf3d001e37f7e02ab4dcf4cf24e961a20658ee797b7f5591b3eadce3
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "77c99d2fad7de74fddf7bd54828c1decd1b34621663d3157667a7cd7cec1de26"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
