# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4fa0490b5d816c2b4fb2c438a6f27791ea56b5d2be297e6fc3e0a31f3e7725e5
# content:  sha256:9fab2a294c2ce01251378c047eac9c5fc3d7aca933ce37e4a5675df3987ebea6
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "52a9ff044da99c66f13f1565d778e37be03862c5cbc5640be18bfc061e2f531d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
