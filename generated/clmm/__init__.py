# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b5fe09b1bc50175f065cc97ec9cd11d6ad8d4f1a518e15cfdbbe74c902e19be9
# content:  sha256:f5722a475770d3bd02c9cb33f3a0b6ce111d641bedee062206b7f794c0f6988b
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "93e156961acb933bebf10a469edc64d4bdac224b4011179ebb7e9997c6b99a44"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
