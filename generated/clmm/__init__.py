# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:704e5b6ff83e77d32509541531b091fe523bb9dfb448ee367944e51a8192d35e
# content:  sha256:b1a76302c0677476418a08bc1a83fdd6e5fbaaa415c1244b3dec803a77c77746
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "8671fd486b743033a31ccbff3c4716d19b701ea70701cf52aab88e79acc6190a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
