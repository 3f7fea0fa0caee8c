# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b1dccc5a196cdfb2dc01d4aee246aa459fa02e57dbcd960f1ef10e29447f6f9a
# content:  sha256:49e15a807033baf348d07ac8a22d20b17f3a27a6091b6c6a6c52d461bc7d1853
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2b3c6e55c218ef8557aa26a9330efc716d15db2173ff841d3520d9b2e45bcac3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
