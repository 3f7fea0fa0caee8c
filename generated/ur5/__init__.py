# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:9ad1edbb897fabf539acdeb4bcf6f723926956402e76da870da8820020e4be55
# content:  sha256:1d49d8b91badb313ff4d9493bdab2b66d64ee1b0f554195c8f2cc7e036f458a0
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7dff0a4e2d5cf2c74fdb8f9f7ce484ee5484594b8d79da61c9abf48909c621e3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
