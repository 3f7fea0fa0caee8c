# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3b2eb26bfed90deb0af4e661a6c1cf8f43e636c4df759c0c159a0b032499e0ea
# content:  sha256:845d375da8238380d9421b74078f34df8e66579a3ca6482f59d86dfcd79ad2bc
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "34f321f16c3c9c21bbc222d7772a98ceb536c6a5d23f4651c5f5bfa52ee6ddbf"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
