# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:50a928ac0ce75efeedbe43e32170959b5bf1402745e328d1d11e99f188a87887
# content:  sha256:5be332d638d502eff590a47be9619bbd4ffd52d485d5d1e8958aa9f7aa64b786
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "288af5120a11021cc380bb1c62be886a71e96a13ff3604207fe2df17c5efd705"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
