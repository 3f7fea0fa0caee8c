# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8c8ad6799e269b88938af2dbd5c4ba9a5168c48950d663a8db3b173d4df51477
# content:  sha256:2f79bba1e3b61e5c91d12c5a51670c181ddcc455a133d1415596cb9a6e3ea94b
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f1ed42cc6293bdd09c56a44d47dd2545c81f408729f2df1b2121dc3267db3c05"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
