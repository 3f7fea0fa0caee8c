# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1de92a8929a2b257a75147f1fbe5aff9008559a9df9886c8462319a8fb6a4685
# content:  sha256:6bb707d0a5ed91d9d85ae1c1a229992347ff5dda6012b2820a7f30c84c44d04b
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
