# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:42dbb3bf05ce7cda34a6703181922342657832acaa548e8ddf213d62e1e22d89
# content:  sha256:8568b108cf97dcb2c2294bab0ef2c701d877410d04b14b58f4ad82e04d6899aa
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "334720162d1c1e9d5d6b4446d73e56982bbadd151e341f25510e1e9b5828c642"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
