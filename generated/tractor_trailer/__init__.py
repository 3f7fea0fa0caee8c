# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:21c464175bca68cf59c1919c5c914f4b444e4aa1372a1ceec7b44222c7ca3a8e
# content:  sha256:f8336d9d947f04e8e6b164d508f1dc6f6baa995b948cf3d5d6c65397aeeb3a4b
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
