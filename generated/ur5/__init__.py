# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3fc552e572b5d1ec28c4263c3b40daeed4741cc12df8048cca28edfd0be4fb04
# content:  sha256:8846c207712c2590ce3cfef6906bfee84f2bcd00f8ed35d1f194b2260a3ed965
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "23b05cc2d47004220029f6969d49c7088a31b946cd590d13c272bf8e9e5b5f68"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
