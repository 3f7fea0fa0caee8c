# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0a7c4495df8643069695cab7de6f9e7fbe8182345542a9620b195b1e2ec5bc2d
# content:  sha256:03dd3b80f5205d81cb83cbc9863168fd06b8f4394680f2d5538ea3591eacc5a5
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d89dff101d388c6a1dd1946f15968886016ed2d0e2960587098fe1226cd0e1b7"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
