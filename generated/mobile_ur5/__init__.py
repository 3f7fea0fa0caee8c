# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:49ad0eeb074ff6da79dc85359799c3ea2d6cdc5e4770f9d8edeea3fdf4758c05
# content:  sha256:f84bf30af21fed72d54229deaaff2a71ef9e91fbae34b7d243d9a8868835868c
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "28df419fa3cdf2f1c38f6c333d606ca7997cf727c2ff35d0a8184f2c2c9664a2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
