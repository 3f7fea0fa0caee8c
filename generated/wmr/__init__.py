# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:70ce25adde7cab05586435fa8793bd7008675746429b9b59cd00ec8c8b9dfc37
# content:  sha256:07e07a155a2662d355c959cb037ff290da43390d26d29d4f3e547e13ee0c9999
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "91a3abb104abee1f175ee68f6e6fcedd1778c823528cba09be0065a23d0ef94a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
