# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:84435db06d96b45ca2ed85b6cac9e658a2efeee069e4f45fb6518ade23eed00d
# content:  sha256:94a17478d39b94a259d46e50c3d3b5e2eb7bf14e7a242b0447a54713cbb095ba
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "3e412a56ec6c08e9c6965d93c11a1f1220e273424510c91f46635236411a9221"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
