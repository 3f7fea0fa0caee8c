# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f066a8249f54f8af0a42de97b373e79368cdfb190c3be77af3f9516eaab0c583
# content:  sha256:8b1b79c60f568aae92fddce45101d15770528900e8a31f687c88b73072d7b3c3
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "866bf68d29fadaceeebf824851e04a9e2a5f26381b706e2b95cb0c0c2f6200ae"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
