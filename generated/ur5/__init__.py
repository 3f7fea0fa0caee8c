# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0f15a02308855c8fe4355409fae27833e60f9d1c5914a1cb004a6e4fd2469317
# content:  sha256:78fd76bbd30db90033d35ae8ad10ecd4b5ec328bdd4d832f879e5315c685f13d
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ed5b8feeea4f4de8df00b5f5cce7e0d8d722a19e9c269c9a41028dcdd1034625"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
