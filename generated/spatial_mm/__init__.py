# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e7be6383ced854fcbaa01ba1ba61cabb71ce3dda0a87b0456d53a159a70cc5ac
# content:  sha256:7327eda774f516ec1585aef539043ac79368d2aacc1c185169f36a7ca26280c5
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1120f78e6faa9b02b7df3dc13751c1a6b1b34c4a8b06797c65a82f64a701102c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
