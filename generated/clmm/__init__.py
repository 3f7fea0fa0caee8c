# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:dda6864a0c1de041778bac1b831e4d94d89909adc714ba854191a7c0eb0a66f0
# content:  sha256:da4457a373546e9072c04879d9b79b39d147f01e15fbd3e35cd6d2559eab6e69
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "3daefbe19033aa5e7e924003358289e3103ad6e4ac0b24c17a9975b5d1bf7ed5"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
