# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2d5715839bace3a3a596114b05c3f57f0ecd1d731d93d672fca233484360e471
# content:  sha256:57d20cbc1311ea29bc9b8e5c0df5d2f4f55f4fa10d8a84193bce7688d6ac9d15
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2bdecc55c81776b8d44ec7a964caa1804f72cf917f63cca4cbd9ea33f39ffa03"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
