# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f06da2dd70e2ab6fe5e1b5f9d21e1b58a5b789aa8e6d8b80e361584642e3018c
# content:  sha256:4d60296010efe4317b5f57ceb597b8f5fcf336cad9993a2e13a05786f3ee1f74
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4914a260e515493280fdacf0dec4eda2f2bfa1cf6f639006fd244cdcf08876ae"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
