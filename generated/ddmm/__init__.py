# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:976f6229967efdd2d97a032f769132d22cfb5e1bd08ac4e6642ccbeaf8f333a4
# content:  sha256:e5046bb8c3891869142b2084a986c0ed107f2befb8c0ab62e85d42876c3ced27
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "746433787d81a3ef058d1b683e5f1a5c011b0464310297fe884cebc11b5bdc9c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
