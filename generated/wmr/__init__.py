# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c4fda0814217a040cd4d155be0be75512270963998b625e479498ef7a5c8334c
# content:  sha256:a9ff17a290ab815752d03fcb3893d4d0661b321966431686e5c40b6dea9a3d41
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9b84968a17bdcec13623f6b725e5699fd887066ef77b21cf9afec4edb625c3df"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
