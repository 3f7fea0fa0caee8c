# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:120267fbf868d06f55eb3a5f97e05b6c11c4ff79b18fe917ae28aad5137ab9c0
# content:  sha256:613de12c04e59a561c864e69eb76fe5095cf5551b0c278749c1a55a40aa8df72
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a1a674f1295c7e5ded5ef0f46a97217f8c56ed200f44d5d8f0f3082952004368"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
