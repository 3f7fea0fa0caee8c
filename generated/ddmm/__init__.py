# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:adc207dac5e9aeea3657d67c9674b5d0ecbca0997cfe76a8a69f6a6432007884
# content:  sha256:e7b97b001cffef2918879ea854688e22e0306b2a87ff47ef8402b82d667b8059
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "980c8edc781130718ae1b65b032dd96f1262cf7f48f7bae75aead6c1b968203d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
