# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:83489b7709b0d7b40a4c98961ba643e1d202ce55013458648420eee0179ed98c
# content:  sha256:df5b71c0a4ebb8b9cc8e878a298193eb8753f7915d20a1e36e1f9c9c8656e9c2
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "6add6650664e7edad15b4bd458602c19db69b45dd0b2c536d7a5aca850c2a685"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
