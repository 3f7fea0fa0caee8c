# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7144dbe82f8a78cd4aa529ad1fb08fda249c7bed5258a426e9716c3e612b1fb0
# content:  sha256:fcf5aca1c944a8407b4a79f2043615839fb0fa95567fabc8f98a206571ddc868
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c590246c0439398e5668850505e05f8a186976b193aa494d8f84ef5de19b6147"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
