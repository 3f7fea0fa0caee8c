# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:9af906418792b19f2bd98e0643fa37b8e951bf80fdf89e3a2e6989cce9edf299
# content:  sha256:25e2c3cd1bf24282d7c3b3a84f446540b045f0d6dd1f606d88e61b5dff47489c
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "894f9c5988106135fe7fe5577b07398ac30b4ae33f3173321ffa94d2291ba1f9"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
