# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e64b3a7cd24dcfc3b4fb5b5a729fea162d3329d5b585dae825ead659fd73d5cc
# content:  sha256:0526f58393c5a0e2bf5540b5cb4fce77069bdf41bd07bb861e3a539e1c346c3f
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e208d19e1595d82abe595a0b86f46a6ce8542a37c715f6291fddc726c4b0b606"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
