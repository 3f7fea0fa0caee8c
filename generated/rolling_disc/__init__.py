# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:415badca322eeedf2879eb27ca43b01f1e40dd2d62127887925b984485c9c662
# content:  sha256:d4e9491c6732050f30d1023055ce62d9377ae1c245ddea564162a3ad8da2743e
"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c55c19048ac8673a0512d61fe9dd9dfe37ec11dd3f8b1818878ae8ed2c8f1ecd"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
