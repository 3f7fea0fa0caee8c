# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:047fedebe39209cc71757d158360147dac1d817788ce9988325f71d0329dc286
# content:  sha256:802ce116c9c5227de5e20f5ed79d858803824bbf36074c1d142e0c8627fbcb45
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "447694be7567b7908b8e18780b8dfec11c23bec35afff73d7c635fdd2585e0e1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
