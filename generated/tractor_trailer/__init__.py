# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8e3ec3bca4ba0d238d908a5570777867eaf9b1e6c59f59aad5f80b49a397cc4a
# content:  sha256:10ff2928e82943e354dbf2c8d790494f053bfa2f14645d072101bbdf6f4bbab3
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "debecbb9cfcf018eb4f1e09d934b344e2e42e9d2f8175cedfaae4626fbf1c333"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
