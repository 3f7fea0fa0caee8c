# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:676f161a1eeffcb42193671af3d5f43905bbe897288f31f17e7f011b4ca56da3
# content:  sha256:2657a33e3dac07634dc3368e12868dca0e83e890d49684e9ce3739c516c1b784
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1e90fb35a93f7f4379321990b725d95e71bd22da0056cdcae3ddb7dfbea2a6c4"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
