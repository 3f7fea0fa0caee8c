# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:37df45f78c2d4f299364dbf83a1d3c27e0a0331f4395a735b13c7ee3e2d5592e
# content:  sha256:806575ba7d0e221395c75f63a7d7546f6e277d591588a251cd96ee0532c90663
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5501ddc0d4ee165c00b5c5f52f584a9f79ce323263afdac32481f937208cb212"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
