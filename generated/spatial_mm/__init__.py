# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d69613b49fa245dfa83a97bfa41c3a0c860c8fefb1a1c17c12772a8bede78cec
# content:  sha256:7cf2fa9b4988ba584d8b239991ea031836e1e9590f914f207cc7fff62d1ea780
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7b2197fecf8d701db1108f3a23f1bf4fad3293ccfc64b7338bf67cdd21bd3563"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
