# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2c2b272e4210ba470de2d50c14deaacb039b8067907a35ecf0c57675a7df1876
# content:  sha256:736ad2a696da8d2d6891a2e6d76fa773a1dbb8dc030b75a51535430cb70651c3
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "3449b98b90e39d8dd57867c27d964387cd4a4c9f00a2fb5b3268ebd9613b1f07"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
