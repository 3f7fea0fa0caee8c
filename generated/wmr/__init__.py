# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f78a1372677ff289815ed7d1b4ba8bdb1b60f998282540328948be80141939c4
# content:  sha256:471d44f81129095dee2cbcaebb02d2f7c654967b7b0f4078fe3a2d6e8c48292d
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5507d3ba0492fdf90e2a14eab79bce8bc78aacc92ef546df0a685bac2f7363b1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
