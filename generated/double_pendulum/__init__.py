# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:daf0270f726969772aebcf134b2194986c588f515d197ad680d0df2d22185abd
# content:  sha256:c667fd90add3b6b8359ef6fc7a2e6fe650663f792903d2b3f90aa89a5d0dbb4f
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e7718f40f2ddc32ecc6db786cfcff23cea4fce76f50aa43034c03a76c245e100"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
