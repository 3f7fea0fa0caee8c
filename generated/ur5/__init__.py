# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f0f091f274f93ea65e2ea50c5fc844856d22cd8a8b49b03af2ca6a8f47cf50cf
# content:  sha256:b3801fd873506296923bd0de91724a6abf848b2625c0c2375164aa2a01efb319
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "eae6117ea23b5e6d2e1b2f8c00958ddeb68075ba8e59452802766fb4ec62b5d1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
