# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:18f438973f822b01e0248ce7bd5ad5a998f226a3821a97c775bb75efbaac1b2a
# content:  sha256:4f52398d05e80af639f20afa85e3c9dd347198db3e6a3e35983aefaf3222a455
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d2f73f900a362834fb9def4ecfc3b74d182fece0d2cde5be4c4bebdc577c423c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
