# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:07dec292de7008ddb34722f193f91b3963430209f42b46b13672ea202ee83486
# content:  sha256:dd2fba0c7e4407244a39c725a54b6bcb3932b93597bb75e345710979e5667f23
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ae26bc37f3bffaf4961a1410fe081c19182f983c53514415ec41e8bc52e83c70"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
