# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:fd980ccb3bfda727fb21ae2b9af1d127dcaafb288526ea8879effcab5db3e760
# content:  sha256:e532df675f73c7ede82ef2baef689b98380f5f629ba0543220fc1bf1aa263cd1
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9c27cfea86b68fa594a95ec3d632c1581fcdef366ef2b2e8be84c4522b763663"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
