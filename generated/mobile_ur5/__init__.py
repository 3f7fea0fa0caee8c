# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f2326e234d967710c4b1a6136f84838f539785a154bcab25374929b5277a4fae
# content:  sha256:d8af5e4c9acf88c9c2c5292705d315d6b3a14df9c07a8a3b4c05cb655b3347b1
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "22af3626a166ccdd83fb6b9724408eef088ab782f615f8ea85794b4841e91903"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
