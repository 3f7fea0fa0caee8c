# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ff9858bdee15239bd5228022f70364697f64b16f55ffb593b2d38ab79c794c3b
# content:  sha256:899c246cce2fafa3b2484fd86625ca3e9e605794e81a31fab5395266cebdcd1b
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2d6b9840816c53cb47190cad89bdd5ba7bac32ced25db5155dcdaa70585b2476"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
