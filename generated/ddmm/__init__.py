# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:981d44de39f87ba676817caa980cdddaaebbc83db649005e91f377e31e13c837
# content:  sha256:8c251f136faecadd0e4c56041979e89917aa3083457d1efb95b00b2953ab338f
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "f7a0603885632b69efaa85da329ae2bcad4f2dc9ad0838eea937a69ce6b8bb73"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
