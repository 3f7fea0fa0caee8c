# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1973c80224504628dfbf357660c093a8aaf46a2c42cc5fc31dfde0f47c9e8eb3
# content:  sha256:6c55d1c6e4111d96655a15defe5de3cbdc81ca925ce8acc970ac2b652dc2d13e
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "8a450adfa57045389dea6c5d838346f4b7bae27c58c79fc2a61bfa6219bb68f0"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
