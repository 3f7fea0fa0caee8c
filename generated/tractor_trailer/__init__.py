# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f5309046e7ee686501da9d4772002939922bbae4d7e15360318f0d93139ae4d8
# content:  sha256:a2bf38732e5be2a5ba82860773cd3f552b36df1a541e346b5d5414212b52816b
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a0fbc8db91cce39a5f83ad3158a52653fcbd75caff3846a3c301910b3c0094df"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
