# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:fd38c91d4864706959514be7e3a571d015f6095ec25b805cd228a40c5ae9c99b
# content:  sha256:49f4c96c22d7d1ae292ae2853e9f2b5c43dd5998e2154ad763789801b796b84b
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "a59282592d489d9c995cea084b0cf4433dbd12b8b8ec299ef70ee5ef89bba20d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
