# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e2d587199b3f14a03416f26865c5d7060ac59470762841dfc9017d9dcc07493e
# content:  sha256:102587759aba0c104ec97c3f7994e0d2baccdba37a62f40415fc547e5e814ddb
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5862414367e43af5e5e316f27a0b2f4d8691fb8bcd89efe503d62b991a34083d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
