# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:71e0ffb2bc7056eeee5775a5c58c7281d7a26efc56c6092ed962b88efb677c78
# content:  sha256:ed726a3e8e1f8ed8b4bee463f0d0438c90fbb8621dc7f731d4a9fe22ab46a183
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d859d3c645d1023f0610f25f6f426520684d04cda1f7727d8b41b805338e6848"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
