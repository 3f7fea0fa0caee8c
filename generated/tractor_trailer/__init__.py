# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d9bb246e05affd176a9bc9706dfbbc2977cc13b5940b1ac77c10f881cc45371d
# content:  sha256:20a4888331af24fde7acfb51fd0d353a081cdecb222310f0f063252a2b4ee371
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "fbcbcf9fc4f2e75a03970e90d6736cb859cd19a12f24328e9696601d2b01a028"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
