# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:60250f106e3ba9a6413de42db94a9104a65cac5bd30d226123217fdc94fecdff
# content:  sha256:f4253c5f0594818d7f7eb64b9c82c361934e6481c9f5ca84a4a3ec192a88e682
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5a7cccf99e86a499ff03033b4f6a520f72c6c0d3d712f35671451ce42a74b1b3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
