# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3fed4670e2b450421c3d3ce5bd28e60aa425201f9e3d124f38fcdb89a64070e6
# content:  sha256:a08cf716067148cebf719f63dd1745727b697eeed1e46cc5d2fcf9a9ff6964da
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "99dc87ac20e6973e9f19183c94ad4a629f29ef676e1bd9fba604173676ac0c9a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
