# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c983555564d515897986c2727e2ecb102a45dcaaab92fc7565b430aa65b4bde0
# content:  sha256:b115016a1b26a6ff0d82fbe124f6be5359614f5bc03a9527ea1eed7995911273
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "41a49587115552e513926662e0791da72446925b9bb7b8c5fbb1125b30bccaaa"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
