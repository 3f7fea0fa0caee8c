# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:27f87f0496aa36a6d464bcc3cdee1206a423f1966843a0e93228bb71761946b1
# content:  sha256:f3d4c7962cc54b0171559eb91e45ef39d23d734cd53f07c6c83d799347389b21
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "cf09123900ee1ccc0291f487633ed17c750b4bfb8ca070a8155117b72b0f7751"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
