# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:cc4e43cf5289341b140d3794ef607f73db75da58cf5e8f09e5694e1c11f78c75
# content:  sha256:bd263d94a72b56fdbf803d4fa359639e4bf640d1c1138c12bd9d0cd5a1168c6b
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "863c4c3eaebdbfa0b02a5d517a36ca9c3ae6a65f932358e9c887cef49924d05f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
