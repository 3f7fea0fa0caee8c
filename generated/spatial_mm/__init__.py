# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1a2c738b4864bda240d4f32baaa5d211bb61a7bc8796d4ab9883615b91252ce1
# content:  sha256:9961305a3d88177011f350333b0badd0d9624adcf2670834eca69dad611ccf1b
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "795058a020ed87145e01be7a4b63d21149e5810d7f899a0779285d5888f018ff"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
