# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:43ff42a52d79a47ad497c26eeb38d2192a32aed9d8ddd40afedcb41e2a15e2a7
# content:  sha256:4f5cfc441b61b662b70b7357045eea8f3d1c8488d4903a2591e74921f2c024cb
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "18509a8b61a10657d3db8008224bace7b4e833fa12e05f852e13ee07fdcd3691"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
