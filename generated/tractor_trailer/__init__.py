# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:84c098640b365f0ed9d48079bfaa9126371a8fb208be978390b984696285faf5
# content:  sha256:e1ba6582771ef9aac0bc36c1f5cbf2a0ac0eebd5caa7d09654e81064cd8644fe
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2e6e3cd657b9bf28077fe3b0b857b89c25bcfd3a959a099e6ac3bf8077a8df4b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
