# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:64e614a9ad3719be9ff3e6c3da22e970dc8fdc8fef114fa25e0e8e4a12d5c34e
# content:  sha256:18a5deead1d71e8a5229f08cbc6529203ebb06999ad8907f674a5d90f0e1fe2d
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "652ce3e73c262f68ff35ef8e5226a9e54cb6f77e7301b19e6d3059b2cf900512"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
