# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:70c3de72fceabdd23119eab611d2bdffa52a20cc190f45a209c3e4a5ff1f0a08
# content:  sha256:4a9d8a28dfdee4ba5124dccf77ede9790ba184ed8c34e300168977dd26e251c1
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f099083196503d067b80ee641529d1edbdce676eb9ebb80a7a8002f472d83d57"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
