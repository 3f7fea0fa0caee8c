# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:fda7ccfc6696c15e35fbac7334d13d25b27010832f7f0402c76e00af96fcb2df
# content:  sha256:62a515431951cd06be5f0c56ab8aad0d2c694302d180b695ff2fffc003cdb7a6
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f931c9da7af9e4c38b2e0b44b727b0c0aaa0d805a821361040bf0bc9c69e801b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
