# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b44733f38ee1fc200108afbf6d4bca6f5fdce5653cadaec05392583d6d35e3c4
# content:  sha256:12bd2ce54f5eead7672fa3c237e99b13c47b883fa8aaa7d8fdb7330b08f2ab4f
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "664426a9cfa3c52b70e4c1b0dd8df422c733c8e17bfbc7ba8981fdad3bcbea3c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
