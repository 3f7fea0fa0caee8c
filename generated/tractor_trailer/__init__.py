# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d24e5033de25c1bea13699e2ee9994e78fb271a8a54caf44d1a69f9f32fa0335
# content:  sha256:0ef2f2fed9427380153b4162cc2714dd68571f138561e76d7d1146049e6a2536
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9854168e58a71197c993919ae7d146cf91875f6fa0995d7ea2de8548eaf24122"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
