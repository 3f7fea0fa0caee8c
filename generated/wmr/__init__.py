# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:01ffcb4395285e3c95138d7e2e93f2b087a67ce35bde326819579ad56a85d314
# content:  sha256:8d8c3843153e1565f6fdd4aaa98e6bb51782909b55ba27bcb0707bb1a9e6038a
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "3ae7e893b8dea19ab66b973c7b33661efa35ae0c5a6ce1ebd9dc07530f2af2c4"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
