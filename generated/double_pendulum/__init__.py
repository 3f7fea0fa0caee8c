# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:de61b80b9cd463151f333bc27f057e19b9e6f8066dd6d40abade199d00cd7a7e
# content:  sha256:a6d5be12145e1ef2d6d18cfee8014d17afb752db9a1547c1b59f04f7e1d12547
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "15ab374b1fb1676d545bb20195b3d96e4d0a5778c3e9f41db2a92b834bca0d70"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
