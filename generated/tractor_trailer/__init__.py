# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:437600e060016b319cbafa80b0e2525ba3a98b072917dd6a4b57f19258f2ea4c
# content:  sha256:010a30cb31d623543433dd179d71eade7dc203f36d0588752e152ba9ebe6bf64
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "fd27a242005c99342752f357e9a341b920078c0c1f71037503f277e24fe2d0d6"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
