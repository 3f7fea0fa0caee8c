# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:39a3cc80548a3c0429c3ea876f2b7830e94dae0df8a61f11b7d633047ec57eb5
# content:  sha256:b523b41e17f76c9a9c2f4ff03e62f9ade4a501edd702fcaa9493985fd52f1873
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "802e3970169407ed2adb2e422eb022f7b764b5ec4cdd7f7c63df5f15189a87ed"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
