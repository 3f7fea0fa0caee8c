# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:24f6da461cce581fb735e1806496a8551edef9ababb9f16acf617bfea8944f6c
# content:  sha256:f9c2cb9a69d60923ae34deca1c97345030e69d6a6887e795894eb04f6a66e645
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "af4b0aab3a6375151af5ed48ecc4d88e8db6e02e0db809b1f47c871e3cac6cd8"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
