# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:859856a93d386ced315f333e8ee0c2fce790402fabcd52dcd9fee79e37249776
# content:  sha256:da4876aa49bb15af699435ad47b4db9d31d4a16074e91795efcb8a053c0cc5f0
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ddcf4aa79a0721984e2e33db478efa2528d4508e881ef3e5a186a849f17096b2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
