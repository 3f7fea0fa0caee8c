# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:9d54b10a94642e75b883df1e6f3a2cd9bc2bf3e921584d1acb6b88226b3ec443
# content:  sha256:2a6ce880318b9a4c9b16cb7f7ccbb46ed56604f3960843524aac4f6f3aa5ab33
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a37ac06c5caa41c58bcb92b62c2cc7f76eaf7dce21e59e530df3a7cfec7cc90d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
