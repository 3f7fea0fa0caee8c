# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5d1ff20afc79b61793b3d891ed4975d06bbd4aea54769b4de5a0540750495405
# content:  sha256:2bf3f1dc69845c0b2847d82746281057d92e30584d49a7d5e2c95db3b2528ae2
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "91d8b9d2ed6576bedadb28ca9b4093c887a1ca7d7557bbb2ffaa765b405d7797"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
