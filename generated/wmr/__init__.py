# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ce91540bc79270e81d83167f569dc9d7cb7cede028dcb7be804643f35fb733a9
# content:  sha256:87ab77fd9a5aead264040b581f3610b3162fbce4564620d3ed7e6d2a93f64426
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "aa93c2259135fba4ec26d72f51bfc4096ce1e19416c867b2a5c3ca32aae7915c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
