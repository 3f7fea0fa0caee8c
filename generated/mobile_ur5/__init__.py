# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2a1a845064f9df6c024f71482685d0aa5acff6a41bda5f167b2a080c4b681df2
# content:  sha256:2e1ce14295d6c38ae0ec9c7e33f7457636f953495a51292689464ac5563b00a3
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0009cc43bbe39bf8e76404e6c16e46fde6702425e8d4182ccef2112e1ee13bbf"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
