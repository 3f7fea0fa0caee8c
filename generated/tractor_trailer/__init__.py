# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2e5d9ea542fc87748b328971eb2db29b33ae310291dd7bc694a6f2745c1961b3
# content:  sha256:b6578bf39ef8526795c45200e5afda73b6e88ad8082b82fcc310c71ae38c20a5
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0dd136523b17fff7aa4659c77d239129fdd84a47f64395beba9b821782524baf"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
