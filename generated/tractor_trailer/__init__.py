# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1ac08a18d225aa0303cd7c4488975447b5a4b1748c404c8a222c06346f0e0630
# content:  sha256:4a52a980380336cd2ee653d1439ae288f8afddbe733de7eb2a9280087de19d07
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7b59735a261ccb0317ff7369b3fb63892d8cf1b7e07aea66617e6f43d2522bef"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
