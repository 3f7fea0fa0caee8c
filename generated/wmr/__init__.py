# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5a09152609c7e84e513039600df88f80166dcc4ec650cd420ecc21d8ca46c40f
# content:  sha256:b49405d62f3dabad71e93266341bef70d30589846d355c0a32b2974bbf3c09e4
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a50fd13553235b95a5b06b79da202a60078e0fb3ea4bfa199b3a1740a9efed50"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
