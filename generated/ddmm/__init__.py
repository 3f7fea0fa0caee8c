# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:971e87b927c8edf47cae15af33ae39281791a19a8a70039d79b8682393600ba0
# content:  sha256:7c68976f2dc9354d569c650d1076d956509416ceba6efce90c5a071757044ccd
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e533a964446cad538f953fcd62feac30598603a36cf45d6a382fb3d4e07afdb0"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
