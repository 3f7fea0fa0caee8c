# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ef5a39da674d202fb2a1ce20b163add8a88085ecaa72896e52ec8cff81f35e26
# content:  sha256:af0594df0b62a5eaba2ee536585cf8dd3918b8ae47436d1ab387aa5fd82d41f0
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "862a08f64a219714dd468244eb821f2433092b1e9da110c777c24566d8553623"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
