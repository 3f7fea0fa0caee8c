# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e006365802ef6ca2e153a4bf67cc6745c363fa3c286124fe6a4eab05d296ac23
# content:  sha256:586b5b5dcfcdf827c5a4053fd74395e33ed9a6f497499fb61497992afcd6ece4
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4114a574639730969d723479cf1adc1803916ecddb960df3662482afe186b366"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
