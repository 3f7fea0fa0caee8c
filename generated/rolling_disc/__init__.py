# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d71dcacc566bffb9717257a7e36373ea58b7d50f56268e2d1a07a8823821d45a
# content:  sha256:b5c2dceb4abce2c06ff147775a90be0c6c59514da47271a41cf95dde764e4c81
"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7f7e599ce087cce815c1c7a095b739e0a401846840102becd6be248e9e28c73a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
