# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:15552ac03d6e002d91845a92f7e30dc12519301ac69a68ef0b2973e46615a67e
# content:  sha256:35a10d1068ff160e065be4ed6ee03956ef25e41a37064abefbf5d563589db4a3
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "28f9fb8e21b26e72daee9a0adda729ca91960f5df5610df14d1322aa2292d5d9"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
