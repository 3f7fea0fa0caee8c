# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:843ba8ac9a9e0f885a9091966d6c79b6f81cb27b522204f650297a4495fefbed
# content:  sha256:68428e63eeee3de6d45453f0742d55322063d34c74d205f81a0348c368655d7b
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "16c4664767c6a193192f90713558147ae117ff3c4116a8a99a1e278c9e286f37"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
