# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ada2ce339485eb4d1fed07a238dc4aabfcbb093c228a4163dffdde1c0cca29a2
# content:  sha256:00a62fd48216d459c1c014c5622769377eed251b3b04db1fe084046a5d0d4c43
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "135dc95bff999ace81c561afc7608343e4c8d6809e8eb36824db94df360873d2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
