# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:46df9457f577d4e4d4dbd95b7ea39f0a7db0305614bebf789ca15deea02f4190
# content:  sha256:c3f9f0b78f6411389f21a0bd105ba03ef8d0bc4a14181d7e5eec5348eb4d5c83
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "a52df3882e4ac160c6e39f948c72c19b116d5f60a4e98c03619fc870fc5ffaab"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
