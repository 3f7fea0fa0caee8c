# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0581a324728c57d4d98207d37b7021c2f8ed6c9596f394076af24a6f606b0099
# content:  sha256:c19aa875a93c5cb78fac8a8cc875d41497fa9b3185e20382e84a0ab569ed6cac
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "110a752714599eb4470b8c71db17db23e0ef8bd0f0c7c241176a3e438701e11d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
