# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d4444b2539bdfb095d455ad031f1a00fe92445dd64e9a9e4a2340b2aeb9a470d
# content:  sha256:8e799c1511cd0a6c62303ff92186ab56a0b2cf36e0c2fc4e77477c8905cde2f7
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "209c600d17afe0c037136f82d93e811d2c68151ef1d31d0d81fea2508063cf36"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
