# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:914ac4388c365622c1d3d565e4ecc11d22ddd663be132a1545e4c9fc40dab2d2
# content:  sha256:72bf7a072fb2510bae94027546f0c3fce6af9d335c024d754205dd94a45a5df7
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "28eb4c38e296b7df871a1b072f53cce793adc1e0c2ae6f0e6b8fc7bd3be45f7f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
