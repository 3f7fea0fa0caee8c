# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b95bfc7a61934ae29e52fc46d99eb157ee8483585ea0af5062bcce555e8c9553
# content:  sha256:af91bcc47e6c1e457daa959402e44b870de6000ebccf245526a42e65811f6f30
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "587fbd71bc523c545aef444cc2bb8763f8b501579f0f266d593b00d3ea9882d3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
