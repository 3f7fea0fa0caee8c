# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:853b0f6133011b73d711d5d62f60c64e21d3b0acd53d5020167ff0c49b206577
# content:  sha256:e175470e68db18dda50828134d9b45435e72ce0e778619f8bcb43ed3b06914aa
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "88dd864cd365219939c537e8563bb3a1e6779dd82a1d44bbc207e4280462333b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
