# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:46bc6607e15c1191e11d09090161b344c582bc64a271ab2e8a0f3ad48d2f7309
# content:  sha256:8acbddb76a19ba24a931d7530d485600d1936387aef71c7e9f9eedabb508f699
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "bc126caaa4c27f714951ef61a0207d565db2587beb15b5ea25b029d35eddec0f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
