# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:45e4acf31bbeef5422353ecb90fb517c9ee2d77a2d7125cc33b1df6ebd5a8565
# content:  sha256:4e878f829ffe2c19f678591b0af5f4625f318e04a49d4eedac5e691d336ec1b1
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5ede2b536336be47469294ba6f6f8d612c55d164ed2ff4309ce5c53b1988ae55"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
