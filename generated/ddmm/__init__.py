# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f5e4180fd4168b00ffd431da9098f40fa01297854818ee36c29ebb9bf0dd1ea8
# content:  sha256:f412f198a21831f99c1525e7166edbcb931172e719e7e72e2d9c9ed0f35b0c86
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9d2d20c6fac6ae80c90ea52257a6c92a6423e797d5ebada9355cd195bb41c350"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
