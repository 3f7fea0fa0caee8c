# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1784be9b5d31ebfad27502c23c3cfdb665a15427c16575280dcce1cd1ae2479f
# content:  sha256:00b2a534b82b17b7281bb7f4c7265ebd038ad812263cc2d4c108c6e8ffa10de3
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "23d7586a5701fe64e4b3d5c111d3d9e78f07a035d5a905395a4c9f88e85bef85"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
