# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:47818f072ad338d580834f633922900faf8614c0b224db8ad2d1c882e03f655a
# content:  sha256:82f0895b79eb2b30e27b8283b86828623c31a2b9ac42d4bac1330682368b9db8
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a33a0522b2b73a814d16c5f15126e7d9b0ee4ba984c41a53c945ddc2b9f6f97c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
