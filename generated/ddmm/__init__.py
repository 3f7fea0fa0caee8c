# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a40865ccb38eac80b6c816be7e6f3c37580909bc6883a75eb8585aa01570bfe4
# content:  sha256:f4f6b3f311fef249cf08a6b7e2c31404f32604b4d7fca1f379c028f36661d9ab
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a5f8813bd0582d3af630553033bf76f7e9275f7ea225fc5d7748967b2bc65548"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
