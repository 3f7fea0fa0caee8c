# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b066f2219efe0c2c741fe173fa0907ea718a1eac0a08e987f358cfb928f1cf31
# content:  sha256:23dafc8440925eab7f1c216a18ee8b5a0e3390a8b5e663c6100a10d81ae420cf
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "e11932d58912a800923f549c2080d1589662e104bf85efabb2ca701b0d920301"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
