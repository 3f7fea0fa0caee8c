# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1acd5b0ac6db23e1f125bc8cd28ae2d468b2f7de9c0533a08360d37550087137
# content:  sha256:7df5ffd7093259918a88161c2a926dd444fe7586e1c016ddf506e8fc2089e5d1
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "42eb4830083c2883ca528a7128dd2f15fbe2fc7046fdc01d490e3365a7ade7a2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
