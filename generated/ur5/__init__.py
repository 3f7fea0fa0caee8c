# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a2fe71c3f928f816d4d1a1893254f7c267969a3fb123ab2a308ccfe9d41ff9bc
# content:  sha256:91a31558a861292ec2fc79be247942187283bdb99ba35c02af4ad65f145f5f5c
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0a9967c7d67f7cb11ecdf3a9e85b03c42110c46e78b5c8b325781d3b9d71ed0d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
