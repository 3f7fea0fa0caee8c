# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3369ddb82667b5e23543f736de39febe4edc24214583df3346ba6c886187eac2
# content:  sha256:896e708da74fee8ed6ffee5d8b34b8357e383727fd48777d255a10db3eacaedd
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c5add845dccdc1ac7a4c78e1bcacad7db86c01570d3639b488a2e66f47c237e9"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
