# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6cbd30a7ec7f5925dbc3ec746384d0e5d02f57d9816ca0dbbb81dfa91241ce58
# content:  sha256:3e174923989b2deb012610b86c455fcb49bf13a3fb37f14286953b480b733838
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "93bd3cdb9799405aeea5a3f6ab7b3e05098c1778b5fb8a295b5a835bd522a7e9"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
