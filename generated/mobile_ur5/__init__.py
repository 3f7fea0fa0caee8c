# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c3d53e49324f59ac5010cc5e3b993c797dc01fc2c50b0d9fe78edef4c789e55b
# content:  sha256:0dbafcfec7169ae280a3eb1c4aead2cdf23a210985d2c93eb73ea67536b4fa8e
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1f8675705edb621e126acf8cc8ab7feed2d3340d3603ddb74889bf459a025ed5"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
