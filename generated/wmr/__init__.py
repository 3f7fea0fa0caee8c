# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0655bcd2cfd9c6efd3a11052d17e9fe9922c887c46b1cf3c29c09fa808e028b5
# content:  sha256:4efd8f0a6fea0fcb4ddd978b2a02df6679819b5a31e46f0c9f5ec9ab6ce218d0
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "960155436f7f10d53a2d9105b739ba76411b8efdf20df0bafef2ed5239a398e0"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
