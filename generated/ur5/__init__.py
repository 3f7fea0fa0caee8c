# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0309084e65dab6e1198176fa86939a4668519d54957b422c5ecde630cfd8a037
# content:  sha256:92a82a6d30c6852e688f57aae9060dfae2e1abb2d5f5bf40518b4e1679bc988c
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a9712e0867bae08616df95ad9cde1ff55e79f463bd7436a17b2a6df63c4c50c4"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
