# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f6fd8036aa0945830e7e35e779ce97a6c900a1f9e9b217ea22742af1b590bb13
# content:  sha256:f6db6455c8c8427c99093c0ad086de71542ffdd1f00d10fc3edb1353161c1984
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f7b445e6de96c15c283c299d074a9ef14cbcb2286c66a84c3396a79393e2e0cf"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
