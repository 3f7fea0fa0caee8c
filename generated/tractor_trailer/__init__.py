# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:fe0d52c80f2458897d5bde5b0531649503e95d33f9c6734a3626f8c715570415
# content:  sha256:8cef905a0df76e0d69cb46eae0a7a958b5718051eee4565aba9ced65ea626d91
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "990fa6e562feb7a07c3a1fae5ffa4e657f91eb700cfe51a3d68fb3853bba014d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
