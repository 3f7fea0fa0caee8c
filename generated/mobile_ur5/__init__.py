# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:473dbf94387c61e7146dcff41f0fbb3a360f03b8d2a9428d6165f4518e088a25
# content:  sha256:ecf5bf0805de3f8d68b8277dcd5d3e760a492b2a656cb51bc9d66504da6f3ef4
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "10ef0469ae94884fe387a85beb29d3f385f6a2c7343c9df92314fc138f0cd6a9"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
