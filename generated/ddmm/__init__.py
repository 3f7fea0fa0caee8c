# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d7f5a5568b820d363388dd7663cc5cf369ba3ebb59b0183b632679932c5725aa
# content:  sha256:3b570e6ce132227099388cabd70beb21322ab34cd66d2b790ff65a1311fb619e
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
