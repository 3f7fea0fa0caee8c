# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4d17d79365b4edcc47d7df133623529225bc2651778687e8d692d35f4a51beea
# content:  sha256:eaaf3a42a81d3fded0a44c405dd10d3bfe08f5fb870e837f9936449808860f4a
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "742deda9e32302495a47b4e7da432d657a08cf2a0d1a470649fdffa8667e85ff"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
