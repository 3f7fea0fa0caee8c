# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f5734392a366b7e05d33175087123fce42452d00b9baf3b07919cf4d8910c573
# content:  sha256:a0545bf9234feb7d3d9b5a423334e2e46cf51e78e7f47b588eeb32c0c5845060
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "3bdceac3baf03d830727e7ad1e7ba8cf3425bcbd2659c0cf272585b17c960884"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
