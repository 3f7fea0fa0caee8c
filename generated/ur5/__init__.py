# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f01c864e24531b42b04d2b3319332333221b34176cdaae3d57395bd2ea28194d
# content:  sha256:02c410b7e4c9bf39b072097b3f079dc94d2670d9bfcd04213d7912ff2e862b7a
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e83e2d9c071b80e7571dc67083e20ec52861f2bd62e2a3abb041a9122d9ada74"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
