# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4436e1c09f8f7e59ccd2333329277532026f53c0f585310f1b926a93497d6d11
# content:  sha256:0c947ddccbeba0784a7af395cbe52a3d36118f1240ecc04d289696ff1df4de11
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "8f2561cba28f02c30c362b5310fc229a9440483cb0f5d668582859026f2134ca"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
