# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:abb81820704e139511bf8f6cf22b04ae7029e80a9486be935e0d1356cd4a0c60
# content:  sha256:88bcb698eee90e099cf179bce3c235fd2dc9cb4615766cbe43c5c5851027d166
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "58ecb0aa188b311a8a2650a56e6b1640b59453cca5e140a0d22d5e03830e51a5"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
