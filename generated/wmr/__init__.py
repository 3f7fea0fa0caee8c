# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:9f2cbf6ba703f738ee826e180c03ed30a867f6d73343b52c8db6f0870351066e
# content:  sha256:e828cee02c440b4eba69a7e7fe643f0f3bc0ea3fd898cde03f7da280d2e120c8
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c727a892c4c72c9df7559903e3a0b31ab1a8d343cb277f1fc352f651f8d6bd32"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
