# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:81f3ca3926017418dab35c56a5ce33dd8fe505d0a4a563439036e8aa99627ae8
# content:  sha256:97d8cd1eadbd476ef67144a67ab8048b2cd9ac9913d31f74456e0b396fdac73f
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "25b8ebc06864af91de8952399126fc36d4e0249e03d734ea194f2055c97cf043"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
