# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3315dd2f7717abef84521cccf1aa8a532c0fd86443ea622aaa15e2751c368c0c
# content:  sha256:3e947389ca5f46ba00d77a0f054b61ef3c905b9008ad945b6c58f420866557bc
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "3fad037b61b1c8a50bf9d4cfa61385006044f1af158b6ab5a67da7807895a7d0"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
