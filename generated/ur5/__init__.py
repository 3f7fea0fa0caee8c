# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2d6bfb152f8e9e952f9c71c0f76f17b039ca65b54cd94fa1a586dedf2b149fd6
# content:  sha256:13e29142f95a199b0c341da96295ac3b336d20642cc54500b71969ddce3e7a6b
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "42fb8553c028abc4a75ec094dd7996e891737a2c6d1ac5d583d260cbe977a918"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
