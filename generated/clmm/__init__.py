# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:48c6ec7afa536b647ae0de500176df4ade2a65d610743c28b4c50175e4b6ee3e
# content:  sha256:0302c5471650c009137bc36949cb9c14bd6abed7395c6735208ba572597f43ac
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "03729ab11ab494c1f40ecf9b38afb685d098e143c797e673c16608b1efffa244"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
