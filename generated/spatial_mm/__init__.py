# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6a6b81e0507b267fe828a957c7671ab9a3cb456832d0b9868ac6bcc6dfb55aaf
# content:  sha256:66ff310f98aee02aa0b5c506d98b34461faad799d1f72ebbac73f8b924e89018
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ff182b6a736350f5a6edb51a8d517e5af4cdb704df04424f730a5e40b92a0d61"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
