# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c1e8819565e4d8b712802f7d069ff809d59a7af59b3e99ab5367929433317d1b
# content:  sha256:b2f6df53e3047e56123cbfb147f65cb443eaa28ac0e53d3a97f2ddc099a93c8f
"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "10a52780ad2c4e121878eeb70204807ee9984c96c6f950616cc9be964018ce5f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
