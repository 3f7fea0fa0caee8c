# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:119b0c529fc47e370d810ad479ea3b6b7b12e4c46a1733a61974bb21c3fdfdb1
# content:  sha256:8e01ec0854ee00170a722f4bdbcecb4142c54893a78eeb7f75f035fda0c31176
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "beec00c7bbe7efcea6bc1b87111627a614560daa5631922a4d9a31ccbcde07ec"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
