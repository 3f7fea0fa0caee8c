# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:333fbc9d146ffd69a60b7e8448c7056ad93edb444bbb8c19787c0bf57c7fc49a
# content:  sha256:dff742db7ea446cec48b11c51967cc0c0c0a491db454823ccb0537a2255887f8
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "64ba00b8969f27710d1939a7d1b8777c4bf13650ec848de57845b3812b3109e6"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
