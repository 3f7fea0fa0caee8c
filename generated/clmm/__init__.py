# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:375baad4ade7d58b211c3cbcab6217641225133fb6de013266a57d1b2d3f7024
# content:  sha256:f1cdd99a3979480dc1e53b4ce70487498b59a3135741c24a054392f9ccd7c34b
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ff777e1b9b580bb89944c5a41e48845d2bd426de8fef27a81369bed9498515be"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
