# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:035855db1f16d6d360ebcf4fcfdeac11e115c5dff0940e6cf20bedc45abb7ab6
# content:  sha256:b5ddb5dda9936a914fa0b2211817beb3f565ef235dee114375e99146d4b2a480
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "df8d0378bced9632ba93ce8535a73d5ebb3d7f12fddb158aebdd4778f043c678"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
