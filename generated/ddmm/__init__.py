# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:9cc3fc7fb9c6d9da907697ed45835f2608d47a27baf27ab4b22324a9bcd874f2
# content:  sha256:cf19bc2250f043a8720ea2430a2bb93df6956b768df9e1375670e8ca7301aef4
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7e812d5b0feb89eacaf7aa2a717b6f3fc78c2fa8ae6fce8a857ca5d17be00486"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
