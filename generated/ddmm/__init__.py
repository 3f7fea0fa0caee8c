# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0121c91df9e65899751de2b3f1eb16f9a539fecadcd5e698b2c94f7be26c35cb
# content:  sha256:3ad3d4e34dcc205d701cdce07268f133427f34d9e7c8a0b8bc4efeb78e417a47
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "39c1c9dced817818c381e9571301c81cb3a16573e4561c5cbda45ca5d989d97a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
