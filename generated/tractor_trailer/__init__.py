# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e1f41dfaf7e6ac30d9b392fad137b4389cdd7e1980f25016c28e0f6e9100edd9
# content:  sha256:b614354c7d2f2ae460c4769e158a753a2ebb8a462018e2530aef3a701a4d4a68
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7454b17898441817e13809c0b6e93a9364633459d0e5892dff8bf13a730517d5"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
