# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:af2ed8e6cd9f7fd05d3787a50453b2514f40a03e68da3570a19857c1fafe2b09
# content:  sha256:4cc8b72d17d5c54421de3c5d9806f86d275dee8c928aa73e695c2d84dc410c0c
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "de0341272d3322f8207a1a03001b2603a1ea340c4c8bf46ee6b7e010fca85f36"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
