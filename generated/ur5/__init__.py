# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1fc9550fc2bdb2cf445dd3075dd50edcb273bfb89b0f046417ff697ff0fee79e
# content:  sha256:311c15b6ac175c601fd43d96aaaff4e5442cda6d692bbee7970cba5d5afcb69b
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4ce35005c51d17776eb4e45f3869cedc0a1d9aafec512b3de57cc241506703aa"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
