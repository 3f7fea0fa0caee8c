# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e5706ff4fbc01a8e4536bcd29790ed5f362be038eead3d6b259c9825f428d871
# content:  sha256:cfb3584ba1591610f35a7b603e7e1b62101eb2d18214774063c6ca01137a10f3
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "27e74595d6b88b0729ff56b88e175d305960519435c947bf48f97c09f49571f0"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
