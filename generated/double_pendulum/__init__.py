# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:9af51b365aa7e797fe61884260f5894dbf702739122cb078aa9a76e1cbf141a6
# content:  sha256:6ec5328ca13f210f6e4bfabd9ac43f4195acfbf0ea8ed4a5eb042dd523e5872f
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "91317c16c24d216b4b85d988acd75e0ab710be363bd8ea2d9ee4c7cdba9d4af6"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
