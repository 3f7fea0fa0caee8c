# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:be6db77a9e5eee5a3adb3ac066102405385c8e223a8fccf2e3fe18ef87025e9c
# content:  sha256:01632e67b03b15d30c23cfd094fbc8a95913139831d508f0f5b203424aa8ee04
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "96945d07eff93196e142114531bfa63572a6f23caf896c92f805cf3a656d0872"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
