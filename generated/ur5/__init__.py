# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:15dc048b614e3c6d97e8ec7cf0bedcf43e34af42355cec9c379a8152620270b6
# content:  sha256:d48ae5eea2539a1dcb2ee695b47e765d86a67ca40a998fec0c01916a18460282
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5b64b510654d884dc819a894ea48bf3400ae28bbcc13d6cf010375c60d9acb3c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
