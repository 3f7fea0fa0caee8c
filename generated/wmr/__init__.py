# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0dd3483d2d680552207f5870bb724a2c37ad9080f4d97548ea6006bf7bad9d12
# content:  sha256:adc7da6d5d498201617e65212dcd058bf93cb31ce2a89b0bb9ab35b2adfc5717
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0ae73bfc3a75988b0706cb9699e9462cdaaf149d37d82c13a73622b4d32756ef"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
