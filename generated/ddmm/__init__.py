# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:90270cfb586b1f1ee959226f8c262430d414684ddb8671ba8fb08a1f94ee3395
# content:  sha256:d10bf26a09060a1ceac9ec6586a328d507a700f37f1d0acb619cf02b2218da93
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d81481c4a862a15347a661824cdc9377c6382be535d468a5a9eb8760b0321c04"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
