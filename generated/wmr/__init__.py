# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:dfa92b11d1d058fc12da3d2b14126964d38c2ca5beb4c63c15fc77a554523f21
# content:  sha256:f30ab81ecb6feced4d930440d3422b170471d2193a1bc8b6306a8dcb8339474b
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "31c04cd05b76fac21685a739a9a494978af18b408a6013ce3fdd5c2ee352c909"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
