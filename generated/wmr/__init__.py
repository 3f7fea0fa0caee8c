# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:09957e4ae1f6c5cb68857b2d626fd4ec49e1cf5002e79aaafe7ded9c817d84f8
# content:  sha256:0ee72a7ee0207d288a98fca6c0eb3e81534de77a0350b6feac3346283716150b
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ed60cccac12ef275af70fc7aa6037b540d8e4c81852fabad2d518d31a2b706ee"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
