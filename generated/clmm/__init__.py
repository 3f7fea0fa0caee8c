# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:bdfd9bbdc39545bb0cb70f35aace9304e40bdd73162b5a89992d61081cbe6bd1
# content:  sha256:7597be756b036e17cdbf9014da0ca69e8f0783b2b16ebf284e909f2f74392688
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "3073606d9a7b367dde6a872e8142f616749c5981cb632e14de249c9fa42e0ca8"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
