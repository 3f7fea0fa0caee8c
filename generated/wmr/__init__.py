# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:76d71c6b4648a08795e9b38fe90e7de9530a3823624a58e45bc73b0ea5dcc744
# content:  sha256:de75287ecfea734d2bcce7f196d8fbb92c9e110537dc0b7727c8dc26b06c3d2a
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a09cd80f6ada05f1dc2f38f6f0556e37aded1c4093c8d6d9f157f1f2b38acc88"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
