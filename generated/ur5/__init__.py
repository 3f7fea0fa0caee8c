# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d69f3f9eeaa6b919665dbd3b62fff691a406735b731e46faaa4dd7117c7edfdf
# content:  sha256:dedf3e6558731cfbd8d29288f9d72006e117ebdd67bae69fb83bac030054fae5
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c21ab1151d57e5b7a86e6eb6c4ac0e3180c3c241e332c1246b5df1d68664b0df"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
