# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6ec6a3301521a976362620441f1675f18179ec1c497438359599122d62e124be
# content:  sha256:3d7cf4df21e91b394736e6effb966d4dc115f373bb07f26d1b6446ddc430f2a2
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "157af63650d25c5317fd8c6353bf10f562e969eb1e6e56e5f985b152fe23949e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
