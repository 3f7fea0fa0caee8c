# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:806aa039c3095efb15dcb730060f0030bda5e9f7ead288ec015262ee858dd66f
# content:  sha256:006f68584006501367dc846ab7da8e428e5072fd953e28a88e86322e45e0181b
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e02200a87c1b421786a7a2ce869ad60204cfadff1200bef6fc93d0afdf41825a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
