# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1cb8a3774890b812ec41960232396ca5236ee62800485054b3fc1cb02d3e8f2c
# content:  sha256:c5b8f9e8d2032dfd5f413de267f09cfb08ee43cea9489c92a259c8191508c48c
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7b48a0afb452d67f2250f9f193fc7a0a8189c4b7f9db80810420b952812b29e8"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
