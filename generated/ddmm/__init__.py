# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6d8f956b4e21c30f44ab1a604e0020be6e689949fbe3641cdf9654d4b31012b4
# content:  sha256:23965a26dcbbc4e1c14827d24e40fa2eb01469c8bc2d1505c5533c33d90324fe
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a26a3f6ba583a811a9d5eb687a1f8ff897333e8b7ca9903865e0f9a297f27483"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
