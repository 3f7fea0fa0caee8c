# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f3fafc57d13e3dea40456a183f1e232fbd7539d188a4b642433c4b978fd03f9c
# content:  sha256:7657c3c43f44e6d7070e1eaf4c9ceb8a7951e54744deaa7914806a000a236a8c
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c51e3b8182b1fe53c9f223625f8eb5464ee1667c362f6e53f208b0ec5acacb89"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
