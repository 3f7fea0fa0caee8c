# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:046ead3a8d74299023253f5dff0b2c346ce64d9777fdfa2a751620e8473cd753
# content:  sha256:2f562341531a9c3f87409bba92a998e120f16f1ced64288b6b750e9c3a0e2b77
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "330d005231dae21988007443a56dd0bb8ec391599ef7e6bc41ba3bc4d6c2de49"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
