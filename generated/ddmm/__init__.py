# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:46a18bd06b79988c6c64b38e71609ec06ce4f270f32b87025ea7ab0b4bd9c896
# content:  sha256:3b570e6ce132227099388cabd70beb21322ab34cd66d2b790ff65a1311fb619e
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
