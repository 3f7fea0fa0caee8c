# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e85053eea9e856b5a5dd0849efc83fbda8d6709ad46784d91b1dbf10d67a588c
# content:  sha256:009cb74c51e4971b806016014996bfd97f4b4a59f47ea09e9c9a578251d6eb81
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "322a2ea9e404dfcdf4c9ce94024c80d4ebc7bcbf632f8501161e4cd07dc16bc8"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
