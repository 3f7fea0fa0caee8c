# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3587261bf248916069e3adbed4baaed9400a4fd126fe9f9266f60029ab5d1aaf
# content:  sha256:693f8c899b183f62782ae9dc64c065794700dff18f8a903df2edd66d1bff3628
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "55cf28fd15e6b932e83265260b55ea6bcb2c8dba5080e1e57118004747dd42ea"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
