# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8f54db66a225b520072db301305b57c2aaf53823a403404f350c5f73766a3e54
# content:  sha256:c56152c73f51d98a5a49e279391cd68aa443efaaec58a849d5ee12e996140a55
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "24fcc2b6a317d3f413810b9ac335a5f171360c4d842c97513b5d6dd96dd1111c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
