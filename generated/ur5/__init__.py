# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:41ce9a867dab0feb68ab7d02954b5c98874d60bc721023bc004ca47db92a5993
# content:  sha256:a7f281d4f81ed3da2a0a5dae0e1df32e1dca880a23f6d76b91b3ea096c9cd2d9
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "55b2bb9d59565867f456771a5d66079ee40583f905aba651c68232a6a99f4979"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
