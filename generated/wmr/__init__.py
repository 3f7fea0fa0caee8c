# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:346cf97ef9b1fb287860befbd878708c6a3ff75841a38a8a7c0003e546c9979c
# content:  sha256:f683338e1175e256f2fa256726ef8468e50965332fa7fe8b61ab94686b2461eb
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5951a62b3435a15336a75a8ddab7fed9f919b49108b6b397fc2976e001007def"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
