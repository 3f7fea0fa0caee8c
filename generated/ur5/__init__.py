# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c07afd18e5e96b52c6b0064067c32030f18848d5385fb78a13e2fd4ef9d6153f
# content:  sha256:54a34b86d06c5805d1ad50c6c21f4a6341555b1b5990bed300a4c4fc16efbb39
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "02887c90ac13db7c68f4a0ff84615d2e3a9caf715add874e5be670b2e844084b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
