# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7f7b370bc5d569ffb0fabd1c4b5db5ae8ff5a39ecc8713311fbfd5b7862b22f3
# content:  sha256:3f6d3621d9300ae604a55ed4e9d9d8ab33d237fd101bfa95df54269ccb698e9e
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "df8b5c153e5d426556dcf0451b6553dda19391d8b296afca6d73ac378af49a84"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
