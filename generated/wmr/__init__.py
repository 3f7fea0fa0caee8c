# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f913019feacdfbf0b2961facd33d088a02582a331a188ea2d39439bcdebcf19e
# content:  sha256:709413d97c511b6264a2ff12b5cadf1f63be59a276445d9971867cc7a9e66986
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9b0035fbe5a312714d33c16e893b520e6d4a19efad72d0af9cf7734c188c2fd0"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
