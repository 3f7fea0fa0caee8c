# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3900c8f96a2bf7e42630e2a3c6513efefbf9e70bf5cbd7906af7aa75573a8f71
# content:  sha256:b9981124a20892944b5252ea9e389cb14c4397e8f16ce0b75489465096d3c847
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "977845e8cddfb3ec63523f11b92757f2d34bc8ae10b2ccc9f2e927511496aead"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
