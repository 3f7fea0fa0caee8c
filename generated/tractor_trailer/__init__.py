# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3446dec7ff7b08ed0c211dbaec94f029fb2707651aab32e9ff388a74c3b2f983
# content:  sha256:06fba8cdf15e7dfe50e50e535e62a7e5b105520b7d6fb0f4fb8471aab810562c
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "453b28897fd14bcb34d65fb918514eec6adaa784a5ea4482f895d8ccf30bbfe3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
