# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:10776997c97adf02a143b2cd807a95064d48779ea2426c316c47aa6b06f7b1cc
# content:  sha256:2af5c8156470527f0a8c4719f33dbad1bacefd12d3cc70d49b1816745172e072
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "77f391933fe4fcd5f247c070e4f726b5b5763b65d72d4f88236b8c33fe1ebc01"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
