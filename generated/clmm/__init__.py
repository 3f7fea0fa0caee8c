# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:380722c7e508a20e83b4fe2dad296d6d4bda4ef1a9f0a716aa433ae3f2cce857
# content:  sha256:b1d7a75300170dff8da1d578c730b60300910fab4edc64f9a0b16ea2f2f2d2b0
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0e476de6c39743510f068f3ecc211a1b2c3b625eb808ab6ad6cc44f1901c1b55"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
