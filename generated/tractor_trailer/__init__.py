# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:74b1759ba31196e8afe9e59443b102c0392a00a600b0a34ae4fcfbfca5a723e8
# content:  sha256:9470bf23e67e9fb30ea1065dde9e465c48cfbd688e5293a4b872fac91655e471
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0b9710283a45e60c16a950453247eedb5bdfb57d5095c4dd2388da3e3d97749b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
