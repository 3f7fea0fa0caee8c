# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4c09c62ef18395483df11d78c2e648f2b127307bc936cd6624696b079607668c
# content:  sha256:e3d913e363597ad75540b70b2090b9bda822be247bf301aaff0b5197f3e5fa7d
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d7ef2e986fbc54e0397fd95b8a4c44b17910dbfd1e54808bb675e5ee0647c316"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
