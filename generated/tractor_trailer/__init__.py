# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d8506a78257cd80abecb3d1033dce2bbecc6fad80980f10a4518804c2c290f12
# content:  sha256:dbf047e77f037a5340602306f9f0e89a3af58f7b0b2ce2050b704ee0b516ff9f
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "60533191eee2445c4d74d4b231b3bf34abba7a162afa515ddca91f15c0048a11"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
