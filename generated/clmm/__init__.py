# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:fa2267d6cd56079a6f7a2fc3502629532b3e0ce0a23d45615a11480176d66b76
# content:  sha256:dc297649ddccaca4315b05383d25dc52ac3571db73b417ee58d18cee73b37e48
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d98b0d5088f0ca92e407cacfb4e7bae7b55f31a28899502870d15ffb8dc5f3f5"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
