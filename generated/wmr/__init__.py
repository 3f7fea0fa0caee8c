# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c29df31e07fa50a2aba660f45050ab078c38885e062935dc83466710434c0699
# content:  sha256:c3c74a05889b1408d7c1d70907d7a3399933d79fd7665378bb026b35a8e94bc8
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ee4f749b29c60fb5be0fc251b35421f4783d02c0d2438b81caaa4543ed034285"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
