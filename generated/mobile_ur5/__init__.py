# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7d7ea78f1dc7c5f166622a2406b6bb2d5a4c387c82f9a0dbe94e2560edae63a9
# content:  sha256:a6903c6ddbb21e63de4642e0915b360fb475b44c64a79d2beee72652150695f3
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "f2e817e1488e1caee65842686ac7f99ebcbf9df211587029ff9b53da3ee8d850"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
