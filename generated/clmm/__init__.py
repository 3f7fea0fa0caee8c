# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1bea99ad33ed08b8a6b7157de7f5e5d12d7f9fe7ef61f4f2b9f58ffd4357dc77
# content:  sha256:1932b0dd4650b6718b227a6e3580c320405135d6a49585f5b0f5f3235eaf9c19
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f7aae51a8daf3e2a2b095c60de05bedc8d389e3729eee0a86a8bbbf1dd3f5bcc"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
