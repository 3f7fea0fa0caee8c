# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7f40a9397b4a5eec66d7e3abbdeb59a6e44d5d6665286025768b368cc72f594a
# content:  sha256:bd5bc18e8581a9f02c9f36983c80f1077674b5286f5bcefd852679d6ff4b3a55
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2c6e24fc4311506d17e856a54f669a2af6b92ff6b069724ae97a259762ebce0d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
