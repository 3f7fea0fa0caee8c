# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c31891bb1cbb454b783b78114011a4a8d40db3e2e682565992062aa80a9094ab
# content:  sha256:6f77601fc71749b0c4c087c6168c20396e16e46831fd504fb785f38950afceba
"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0e99999f4148fab80f9257d2fdf672fe0115b56eb33ef04e0be297aaad4e4e9e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
