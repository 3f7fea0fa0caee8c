# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3dc6f26be957b45d081641516c6ded0e4bd2cd18b1289d7029e3a6a3383a7c2a
# content:  sha256:bcc0c3e7893c7f4723f034019631017ce35453b679bd325960c2946aa49931d8
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e3e0f842a4f41f5a52dc7338c8732a38d35914bcecaa483a91a4ff24f5421540"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
