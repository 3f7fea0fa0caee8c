# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:209cf30e2bbe2608af493ca1a61e3db045d23b873c57cd7fab5cfdf19c6aa3ed
# content:  sha256:a619c7b788f01897eac403f8fad8caabc6f8325b98f4bd506a531478f3994918
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1dcde8a10c4334b044186f92cb4ed4498c0b013a64cd78f77a963e2a77506681"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
