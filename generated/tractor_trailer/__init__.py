# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:fc61fe196d320509d347f6ad5582de5c6d2e52a6b538a3f837b63a37e7ff67a2
# content:  sha256:a165e7415c8f1f891b9872df210cbe60fde0ffbbdad1670a36847fdc7c6a1912
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "641db391fe037d20cf2c374be5f45263d79cb02c6127f62e0033b578495759b0"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
