# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:bf87de93a4ac994a4a92cb67f8126b32e4cc15190c5a0283149ef1ab9fbdd386
# content:  sha256:ed67e8734ff0fdf60fcb26e1335c50fa1cd6de0548466687cc27c8a9ae3fb7d6
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9d2a3b57111588845dc2ad2c6e148aff2a1eb68a7c52f652a85a66d3121f6e87"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
