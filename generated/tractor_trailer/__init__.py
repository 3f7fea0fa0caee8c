# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e02278081b53a63d708bc5cdc90f7cf9941a2883e4cba73fb04e9fc17415e099
# content:  sha256:b0e8847e4b626291fba727c83e25281985b3ce94d1db28723e67f53faf40775a
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "82eca62e075639019edd08452e26ebf3835e627f307aaff3ce464926a9d6e909"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
