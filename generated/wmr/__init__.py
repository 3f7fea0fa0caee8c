# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:438bcd91d120fea8bcb8c6c9746c7b1737bf5e8f7f93afd002d6fbb07a427b03
# content:  sha256:5e8cf5243c50949086305ba183bae5c1c64dd4f58428d96b64b52d3afe7f0379
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5c05d437fa476e2110cca4db17cd2cd3343ccdf942bbfccf46e22c47efb0ef25"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
