# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b81bf33ae2cf8a0523786e217cf32914461c2e1ef3a3653613eb0e3b1535becb
# content:  sha256:42c2c7296dbcbd82c0a33c291519461f6d142bf18ad999a91f344e6577add07e
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "64d80cac4791c809d9e6245b28fa291f1169f4fbad51e4751cc4bb54b7a82de7"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
