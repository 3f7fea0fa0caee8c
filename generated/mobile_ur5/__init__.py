# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:689c8eb3ccafacaf449def081786dd36215b3188954c9a411135449398d2dc56
# content:  sha256:6366eba1415fcddb09fa2109c3129d20926702334f767832ac168970a52b2fdd
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ff51e4e43dd350c71c3be8331921d3801259991243c9908496e8c3d2d965f7b2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
