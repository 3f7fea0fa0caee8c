# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:891f51e2163f51b7b7e78518c18a39e7c0ffeed0b6d2ebb92bd7d2ca02c276cd
# content:  sha256:a253a0583430307c44d9e82fcf9b45b0f322071a04af2fbbf85965e1ae3497a0
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c48a0eb602a803471b1f74a4f7eda8d7a24038bfee199569b44513558b825322"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
