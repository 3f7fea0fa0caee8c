# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4e86aa37709b8391dca425f367229ad3a1a084d652b12b76bfea962203114c9d
# content:  sha256:f0f0cb888d8cdbb47071d4ca436d9c27fb6445efba84cac2f91cde97942d10b6
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "224645ce337de4b336f222d4122cc34232b0dd23a4787d5e8dc498583a1c3b0b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
