# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:365ec5e0e5821ccd060cfd9c9e5e79c9a5c4d212ca7f9e3f4102545c036e890f
# content:  sha256:2968cffca40aace82d79be4f04799fde9d78feff80ba8adeb8bb95bd76d07058
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "769fb7a7ea6f879c913fef9952f361ec4048bfa40f34cd47dc5de7092137d422"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
