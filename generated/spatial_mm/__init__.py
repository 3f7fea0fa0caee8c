# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f59e3d6814c2c89f1b2813060f24b891dfe9f7fd5e83f0fa62890fe2c94d9c76
# content:  sha256:66a53a8b630eb1ed531938cd12483e0a3a2329fc2a6f550b31183d70a717e587
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "3b39cdda02bc093e694dd33eb9b382db04fcbea035d0cb1863365bbb56131e8a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
