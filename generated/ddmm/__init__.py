# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:65e5c397282b6ae03427346a0ce2b4c59016b251e008c2775cde6bf621645f31
# content:  sha256:67a7939761e4c8de30238a61a9d7d39b6d513c8fe48ac509c5aa92a45ef924a8
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "33efcfd7ba1e74e8722a256fa1d3f2b95bb38dfed9e7c7975458e82299527890"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
