# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a31683b52203bacd9c21dff74b56c29aaec41f00644b6d80e57bdd2d074d5226
# content:  sha256:f1dafce7bfc78f65805df6400cf2938c44e23f3b3a3991502109f07c9bd37bbb
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0bc8366e4e4b423594f457ee0170be786b8982c7a27f659ffae9f06212a24a10"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
