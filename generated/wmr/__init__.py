# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:433f4ca7b22654fc083996c287c8d3921543ad389cff1900263f750b1e707ceb
# content:  sha256:0de1303beabf7503aeed3b37431e9b684e4894a8b92861c4b44524356834d9bb
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e829f032a1fde2078b54df9dc6a2910ca55694704d4aefbf7365ad5681ed0458"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
