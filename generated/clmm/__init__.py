# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a1a157645b2a4cab16617147bfa153d45e8b8d64cbdba348d8bfc41bf5e8e9d4
# content:  sha256:2da493bd62b6869f8e7ffb04f3a2e498d2e75f423e01381bdf652c4c20c26213
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c09010e7066822a1b3d0c268bec894602e2ac3d39a0097a6b524c0799709f656"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
