# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:73a3d7ae7de33123ac339e338627bb1064078bf4c0daf9aa0d5d7a7baf32d8af
# content:  sha256:8730791fcddc704f10c9b4eedaff6b98154478d384d0338634651064fb2434b3
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "28bea5914eec63e849c9cf082c83e393ea3ffbc9bb2765028745175e3bc0e592"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
