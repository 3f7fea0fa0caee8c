# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5e28bf9724ba29e265e2db8d37b7f9c3b2008f20defaecce825d45f9c698a5aa
# content:  sha256:80ff3934843e810c71b75c5d7a5833f99dfcb052bef3c8636fe833bf19697140
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "05abf2fd6e3abd41ec48f48474a71bf32f461a503b178d5542560073c305660f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
