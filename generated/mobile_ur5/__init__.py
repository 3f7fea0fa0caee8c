# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e9c8cf6b96a41977c137cfd0947c944d017f23815eca8860eec8717e466c4ca7
# content:  sha256:87a3c6990ce544a7b39803dd0e568fc3f3ff2fee5178d86db5980b4e1e7c7a21
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2698a5ed11709bc2d8af3ca5997d4610d37b2e4370a04f65295d94242c78c2e2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
