# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d05632a7b99da6df0da59daa595877272c2f8ddd75dec7dc6695f720ae3fd865
# content:  sha256:8c2381b27a0a960d26d2555a49b0a702e3b2cb19a65781f26dd8eceff86344b1
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ef2ac6ff9ae65730116706583dde10c531cf3427b7ea4a134beb8f9ff1fe3e3c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
