# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ddf7c6ffbe4d583f9ce5bf268c441ecf223f8f2469bf1f92dc0841a39f3a40de
# content:  sha256:677429c1a92f9b0f57668384dcf2cfb0e464f93627c827adc5a51454d73f5843
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e83e18a0c71295c16bc8b79bba342841122da342410c1daee66dedf94d7e87f7"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
