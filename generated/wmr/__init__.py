# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ddabdcc46dc163581c6661b6ee85e0067c1527791328cc071424b7e04e311f96
# content:  sha256:e12192fe36f6ee625fa5dae51b27e6eb318cbd9f8107659df8a732e1f7b7a019
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9f672da5b5ff73dfb6411b93a9e99148b8cf95d691bb7232cb2c01ff061dcd67"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
