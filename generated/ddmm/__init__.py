# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6367c5ebf24fdce807eae1dda6eabde05adfa23cee549f1c47d4a522dd3c105e
# content:  sha256:0d4004da9f3ef94fee982e9c4841429cae21af04f13ab67c4ffa4b2425289674
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "017127d87fcebc6fef1c6528c7b4e4d1ce8fe04b5823ba7e33b7d7abf93d8c93"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
