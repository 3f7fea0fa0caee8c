# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:65a746d5c9fd19b9c2d94de1d478fa8fee196f7a2e5e22394aaed30ae534e499
# content:  sha256:c1cf8a341c608ce206e926109059a1ecacbb06e062d6e0404dd159aee7250b5e
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "fce3a136de7304198130d7e5798d4d34a09301cd93113622bc974d8fc2f9b974"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
