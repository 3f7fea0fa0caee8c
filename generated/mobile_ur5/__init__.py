# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:17c01af661a2bc928e685ae2a8f78da93a3dfee3bd3fbdf59ca2defe3c75fe7b
# content:  sha256:86aad067de61abb35647bf04f3248e576274c68e961fa1744add47434b0a1371
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9a1c687412316115317aa41d0531f646158f5bfeedaada75a8d78eb31cece147"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
