# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a2226ddb5536fc6f6bcfb9bff0a6ac92afa22f54e1f56df12a83489be53d245b
# content:  sha256:c3cd254e619e0d48d92c08f8f6d4a3bf220b90b6fcf9f22071afabbff0b61c1a
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ba2098cafb9d8b62762037a8852dced0316bafd763246f02d5f2e4110ebea6a7"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
