# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1ee512e6bbcf7cedb173fa21d3a2bb790e88798c7f7717a4fcd0ac86ff3a545c
# content:  sha256:aa484929694a22189a7462b39ce57e9e53d0b7933474fa663338fffd0bb92afb
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0e579451d97a94a439fdbf7b5ec8c5c6c4c0dd9157350cd35623763b3394ac92"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
