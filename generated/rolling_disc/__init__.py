# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8a69095dbfba4c5a549059b241ca98d14d0dceb777fe3dad38165309169b4aa9
# content:  sha256:c01a42c75643af52e16adc41ffbccb4d46dbfdcbf02ac1a32b3b4184a4415296
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "aaf9c425bc6cc8e12fd020264e219d021c38b66d8a0340b4cf8f5732e027637b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
