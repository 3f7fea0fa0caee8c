# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e1fd09dbae67e9796da9a0aae884b692ffb354f2fa3501b118ddf947dd47d548
# content:  sha256:78e848dea4dbc97b8ef71a901e7c93190455bb399e9a87d00e15406fe794bb75
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d2f5497d79aa3e3ff055c8b9351891a72bcf3042d74557497e2527c0da270e59"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
