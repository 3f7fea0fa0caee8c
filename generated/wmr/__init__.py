# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:93026be083fab2d41d31499e88dc961d337ecb3444983a90832fe36fd3612a4d
# content:  sha256:9fca905db2ff5dfe8a454f6ed21d912a0a445eab25b9b0f4006ff61979b1f908
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0bae534c64b15f14a3df88fbd3229e81535d380a55cfc124de039b7a005ab22c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
