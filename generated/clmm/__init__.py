# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:967aa0d7b90e2e143e0f04f7d37554e7f1862d371e45ef18b215012177093c27
# content:  sha256:b1e666be4709740f91ab07ada9971d4e05a25d6197b40a0028385fb5a6a87063
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "cec589dbd8f5a82ec14fb24b3449d658ae5ef25e72d1c557b27a67bbcebd312a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
