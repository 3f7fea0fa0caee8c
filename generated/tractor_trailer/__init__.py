# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a719840f9dd00758dab986cb5d1c14d0512822c0a520cb42a397b66325f45846
# content:  sha256:1a3d7528dcf4e74d7b8beecb9f04715db395d3a503ce5a163a9950b12d69ad21
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e0faaf6f2939d51511c18e158fd03cabaff5414b4cedd8ce92de00b2af60ad08"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
