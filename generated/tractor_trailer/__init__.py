# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:fdc7c6c6a66e82cd1d111ea6c7c87ba4a90e89bab2b5b7edc3e25cc600db2b61
# content:  sha256:da02c7c33d41be8afec328cf0f7246dfcf16184caff6078c519c0c3a91d11e2c
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "24a662ace5f1c84990e2f9b3a928552ff87d4b627ba998e1d053e7b839c1c6d1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
