# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:eedf7bbfdff696c6b02423e65281666a23e13d94e1443d2b6bc38287d306eabb
# content:  sha256:c26def3842932ab99b99c4230ad28a72f880ff73432ff0bf8165f84432c74e4d
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a0f085643152540c5ed45d16a45621c3f5b446c9ad1edf5d29556ce654bd7f35"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
