# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3b13b1ef9d05fc820208a4612e9ad61ba7ab8710999ed264de0429134bd4b320
# content:  sha256:3d957f796b8797e9cd4e1becdfd03487ca8ebeaf3815e0ba2cf87a801fb499fc
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "dda7688b4d9ed3ddfb0d79ea17efbd5f053a093bbd705b70bb708382840b5fc7"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
