# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5e243d55f295e64914b4207c5874319d2fab89438b819ba4fd545d1562e3273a
# content:  sha256:5383e107bfd81e1a8b96e754a8cf40e4b2ada130349831555dcacb16edabf853
"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "27343617d3d88212608e7eabc756bcf280b67336c8a0b3c7b82f48d3834c8899"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
