# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:060ae43f8cf1fb1a5a8f4d6c48850501fb1b55e5ebfca113ff1b0877dbae6455
# content:  sha256:f57d8a8fcf4287bb0505b8b499b80939919487aafdf1ceb3d136312468fbc5e4
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "096d71486113de8403722816bbd248414e7c7cba7caea34dc4fce356228718bc"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
