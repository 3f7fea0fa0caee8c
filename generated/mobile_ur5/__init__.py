# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d0c4a9318b2a06251192cf0b3117d754dc6003f6407cf5339f56a61273ce3e8e
# content:  sha256:0d28e9e48b45c1c6607cbbbb00adbc9c16732218f43a8cae4b2a25fb05c1a079
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c95993ddc38d78f91f0e0024d6e8d303ec97ec417a9909be638572721e6778c1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
