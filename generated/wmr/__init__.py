# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b3e95d1b091ad2757003cc32b06da118dded880b0da3ae387e7c1199c1fa4b0f
# content:  sha256:6a20bef93dbc39724e142c7fbd8cd0d7b691085eb0f3d9251235a08e43256811
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "73d92e83b1f6f81d29ae3bf9c0437fb27a278a9ac4a138c422d1752ec81f364f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
