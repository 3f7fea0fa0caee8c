# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:eb6e2535b56d353673399f667a3e85c183b3ac64277450da9b21976010b6b3c5
# content:  sha256:11011bd9e16c67183d2a3f7f9aa74136a228fde3c5a748f923c2d678c82e9254
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9da9eb1452797d86d7cec0705a6b30001be55af1976205fc44e269e790105849"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
