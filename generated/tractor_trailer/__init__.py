# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b6f3b1bb1f42c380264cb6fc3ee9025b2e8a74c1beabe650244a545dc960de53
# content:  sha256:230f6aa425af64cca96d7c1bca97eb042e79ea33ac5794508054427a4a874cef
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "47ba9093a9cac9f4526ab754b5dec795d88ca933dda578c78472139971f8ee26"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
