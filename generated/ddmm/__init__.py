# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:88b2d999950553bc4311a0631c2b3d27818af82feacc18da1d55ecb8c2bdec19
# content:  sha256:77e80283726a5305cb2fd3c69a9d55c4d0a8dc49e5185cd65dd81db28189c351
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "fd40046700bff4e7894a4ec1b9000d94bb719be319ce00538d6a578c2af43f04"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
