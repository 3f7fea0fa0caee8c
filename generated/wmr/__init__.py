# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c9d68d0773459792be21da2be424d1afffcc6b24bdb7f6c094073d2854a6315b
# content:  sha256:c82b24f926f0c8ca86b17ee8a00784c311b74ab5f4b4b5f8bdef73ff1a43254b
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "67d7d75541227feaa54391a856cef9a1953ced6a604a9eb68fb19edeac10ef04"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
