# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1a231512e5a8cd1d6a8c73df50f8183cd37a7bf368da7931ccf6709fcf0cb7ea
# content:  sha256:e6f5791ee42329af07dd6bc6d56603f4bd0800805a965f72ab932ad3dc413bdb
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e1f295a1a0920d8cbbdb4c39ab34d71ad77c5deeaae2b6e11cac821866970f28"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
