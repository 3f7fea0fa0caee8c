# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6683975c8b69cd7e4d3b1396862b44236849d921aca34dac19be3a689308700f
# content:  sha256:71423b49b8f9ad2f826ad331fcfbdcd07d59787d3d9cea3b81c78cff2d07e012
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "cef8e2397927703fed6bac8a23f8d7119ce17e592519866b6249bead9495410c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
