# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ceefd73b7517a6a4f279c79dc7f4a359df2991b54738fb43d63c47fa28c7eb58
# content:  sha256:882393159f4414734dfb2ca124a3385c682576a2ad24aa16e190deb2153d8420
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e6c8d67593012312f143c96d2a4bdd53b9749ae389b80b3e496862c949a4fd55"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
