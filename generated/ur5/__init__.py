# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4429eb5d2a703e00ac6ede90b77cea363d458fa019c589a888ac50f136cfdc13
# content:  sha256:966d3cd9522aebeb528cfc1a5e9d987e14517b4fb097ba73e656b9230a3324db
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "d5f0683fe6019646baf7834821fab5336c70910695c82fd670a5d473e7fcb525"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
