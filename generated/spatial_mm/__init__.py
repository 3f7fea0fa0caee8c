# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8aaee81d09d483fab89efe949f1f2c44bf06a0ccf27fbbb55f0a7997085d4b5a
# content:  sha256:521a80605a39cbb28da80c320b1ac571d89b65854836bf1f3f98a2310c68f5e3
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c4151487194a0e7a6a520bce6ae1bc1c015f9a5529ab3c37472c8b522b537c94"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
