# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f549a5c2c2fede850c599cc4466f71f46c99bc6410ef6a0f31f5e25d64e339f6
# content:  sha256:811305a661c506c37e271a217ed6d27241bd66b5a935b0d7d886f94f1bccbc94
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "df6b5f766a3cee35b28ccaac262b1c89f93c0b2043c1ba0e17ca0d178e1e7b06"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
