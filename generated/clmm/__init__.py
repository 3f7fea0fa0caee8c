# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:466d1a9e5a4da3b76e6648f0ea32d79a3160c2de62be05945c48cc43daa9b4ba
# content:  sha256:9169096284aed7d0821e88133289bed5db1d330378b63b573924ba1b9adedf51
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e7c27952e3696c4473fb4994e14ec5739746601ca5e035095b10bd0a1e6b287f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
