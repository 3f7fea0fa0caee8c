# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2a90710810e459aa72386c5a86af71c81231d094c16d7f91203d1e4908cb744d
# content:  sha256:7e6f7fb128b490df3b9a0feb27fefd23771b9814f968c1122ee8f8bc3ff5940a
"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "472a467e95abb8b8bc3768089d12e70ca96da578bdf4838f86870a3aa84fd22e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
