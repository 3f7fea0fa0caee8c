# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4180b8bfa694fbe488b08997aff5c66a63557b39fc52eb24713d5b0b2dfc08f7
# content:  sha256:5d356ff62fc56b8fe1cfe05769d321808d4b3ff15a30657c0b5ce93d66399490
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "6062df42047428a6dc18f99f9e63a3bb7fe6b9c8ece48c2c77f14e640a6455d8"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
