# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6d9b8417a86915c5ca0afc27c1a3a3a004ee34528ccfea76a630f9c772d41bba
# content:  sha256:ca4b8813603781a7c872e884f42a82e322a3eef238397393dfa1b889405fedb0
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ae9d25197634cb930251a3b71023a7edccf5c81628dc31a8d6ff8041b673a69a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
