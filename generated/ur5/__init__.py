# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8e77531725082463dda368f0adf0231fe3ec74b57bbfc9f3dc9a58f48d4ac8bb
# content:  sha256:4b64ba80fcde5e27d87c053ff694bacc4a2d805b9ce12a460fe9a7b833646402
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "6deb0555f8e8cdbf7aa92d03307f1f911d67f3b15dcb634f6d7dc61eacc7d114"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
