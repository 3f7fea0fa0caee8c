# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:524ce8e2bac62bf7d50f66e7945cefc457637c0addae00b34179a70671178faa
# content:  sha256:5a1ec0b78efe309251eadde9a67b472f1aeb2451bc00c233d42aec781c0e4abb
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ad434f357bcd8d4ef54543186b5bd7624c2cb6e2b3ea851c3e8fab161fa03329"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
