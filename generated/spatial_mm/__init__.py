# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:cd079c6ff3ecfe856515640cea6dd094b4d532fc730143acfcbc96eba3c45baa
# content:  sha256:0b053ec50c5aef2c6a2d625e53e2e52217464fa00d134ee5dc430846b7537bd6
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "64edf8b0c06851677445b1c641b01237e4b762e1c3ccf9ecd3cbbe81d1162d2a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
