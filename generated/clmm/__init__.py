# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:003b8c5d50c9ac17a4b8c2696c5a5333a537f4ab681005904124f1469d8583fc
# content:  sha256:6c8b99f88bc32fd5d16cbc07b20f531d34e5b65e6db819d3c34391a3836c3ed4
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "221ec39d968eef08ab84e24f64742bc9ec7fa1cadb64fbeb355d74a66673578c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
