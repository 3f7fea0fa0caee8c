# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1b51195e72b649136409668a764f7df484a477c37b27ea44f9eb4116434bd368
# content:  sha256:2bc4b18aa392a5fd5c33e8475fbb3fb41bb2ad0b76e31477859c49d4358d6fd0
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e8e58c205379cb2a7bab22368aa8590806c803336b844a54a1c6e8927c26f071"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
