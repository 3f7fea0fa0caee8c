# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e7ada2c99f418e2ede7157122dc4cc326a43daf7de0d43e9661a2d63171cdbdf
# content:  sha256:9686aa7acede477dd03872750527ae63c9057288abf48cf3c0d18bc90e746b42
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9eec2e2508656dea76cc1c2cc91ab639cfe8c963890f6a79cde1fc3b7b7baa0b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
