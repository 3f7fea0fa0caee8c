# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:12b41aad1a51140e806f92611d8250af8802595721a2d8d3bd067bb5f9e380d8
# content:  sha256:ae4c4c031a27915438cbb569cb5b0ba8c932acf945c0d2eec3f34bfd8262a250
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0a8d5c877774ef32a605e6594df5ce729662602d1b2f57df7ad13314df2087da"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
