# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:cd97c143e3254f056a851c36d498d3cdf2a9cb6446c8e5ce43613c01b29a626f
# content:  sha256:6e2edb98f2ac73e4b1d633f5c77bf0f2ba50a2a63cabd7989bdef13af6093afd
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ea66cd1597b83a9a4c961f8bd1d35fe4dc4a39f0c0e74b1218452b3050e71ede"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
