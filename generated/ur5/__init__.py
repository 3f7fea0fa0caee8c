# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6d20706e43b430613312f56293bc8f1883861f34ca316326be23ff957f2ef8be
# content:  sha256:9a35f7ae262bfe53f01268c0e4c9d5cd0ce28cc060d7e740b2e767036347ebfa
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a8af52b3c3e67e93bb2b078e8817ff9c13951eb7a7c8a832db889a523e338025"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
