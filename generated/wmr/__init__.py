# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:cbaa62e9d6877e76ece45fc200f2c45e65dad1f7b02441ec9c028d14e1bf6d68
# content:  sha256:d1b49b0ff22bd84b232b408f0b9fc42efa216d4def9bddaa2a020945304cc702
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "97bce66197741ac9768fd3ec30fd3004dc2b846d1c09a6d9e2902649bcbcd2ca"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
