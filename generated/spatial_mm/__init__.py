# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d99f4bb4fbc1e4a2ac15beeeedbc11853a81a9fbc2b9325fa873a7ff5abc3d0b
# content:  sha256:97808ff4ae47a031cc5d3814b9896e84fff2639281e9bee6f0064e31b91f577c
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "10fb14e83513996b388fd6086325cef967b8fbac8853412ef748f94023fedf37"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
