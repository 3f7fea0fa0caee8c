# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:dc763bc0dd200f4aac0ad8d36040f20e72313a2f05d83674c5cf2bb94a597147
# content:  sha256:9ea5d344aebd5fd7c1791028c638b78b54d36902b694c26e3c15d05179329f8d
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "8c8cbcbeedfb0bb2ed7dca903d2dc59e5168d0389488063e75d713e3a8e12a39"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
