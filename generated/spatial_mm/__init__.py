# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:79a88a454bffb435c2c0c0f33fb7725d4dd99ea2d24ba0fc4fd3f2ef8b118627
# content:  sha256:f401ee6c16671617809ae2667363f2085a63e93d7add221e145ee8e693673ac7
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "04f854757b82f90f2c9d9558cb146408006a0010e3781eeac17f2b9618af21ed"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
