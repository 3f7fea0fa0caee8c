# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7976db86c34c173745a565d05bc8b6fb5ea880f08417085b9e20d3f0a86e22ef
# content:  sha256:8aebb5fd99c1a97a39fe23bb29be6b875a00f31597613d456878097fa8e58a92
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "8c34e1667b55ac8e26faa4d856a5c276f70646943bf3d2ffbe57b9d670ef57b4"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
