# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3e784cda96479d25fbbb6e97f60939cf40b1d1d72b675661502c5ba0a25e9881
# content:  sha256:78a17dacb355f816d11f71ad2d462e726e9c5e8307747bd8dbc21a69a982d904
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "5e4ad6965e50855707149221ea0b5cfd144b9da7e1f2735f937be3a54c5d5709"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
