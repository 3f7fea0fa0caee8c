# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:dcf82e000502678c3731118a500a65670e079b9550fc31b4f97146dff97c20ff
# content:  sha256:8f18fc11ca02da2ffe89443550a0a2b8ed6179cc752851e94f8c7f2a3effea11
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1738cd5b8deba4a502cee83fe89198c01811993f4b4b9b6dc549a27274643f17"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
