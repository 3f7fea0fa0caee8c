# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e5ed4f4153761025e790f2ef1e5d2f9bd75d9199d3c62350efeaef5e2d1b47f8
# content:  sha256:ce83fa0960a90feb0ec03cf3775ff124df4c22299cba44c1e5fdb293c8515e8e
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9c4efb16589225fd531b7c478acbeb683ad8d6a88fb730931f14bfa4c31d9298"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
