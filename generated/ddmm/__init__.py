# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:fde303d786b5d55623188d6386eb28d693e6a70f1217560e035d5823cebbc029
# content:  sha256:b959b208c9a325926dd090fb3d3c3fab0851ca98a3035f34fdb51d95f9c5555f
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1458007bac8b11537b60ac27025e5354fdfe09e73f0a0ea5323bb1afb527e2b0"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
