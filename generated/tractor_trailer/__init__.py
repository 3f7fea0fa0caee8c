# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2d06708d13ce0f899200917cabc0128621385da602a3730e5969b73816c575cb
# content:  sha256:68816010009235531579c2743d820911344d8c83ce9e9d2d9231377b055d6b88
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d65825681ddb971b7fce6dfc9fa395563f51b25c9035cf91be59efebaa0599a1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
