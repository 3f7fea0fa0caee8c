# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1b027f257309726a891b4e6f71a4240b11632306e45a292b62478bc7fc31c2bb
# content:  sha256:24b238500c648de6b45b311b75b7d5de768ad8ec14199f0d371f375a90c6ea6d
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "ca6f9e718e164fc46c1cdc9f300d98d08ec69087a64553510d33983e016a8598"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
