# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:bc6f2de0eb2b196f81ea3825d938f2e44be718da8e3fff51c23023b0e425927c
# content:  sha256:8ae40735a6bb4a1b80c77897a7c742ad5fcd454224fa77581ff167dd3c6ff6e8
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "e49c45415fa5ec1158a6aef83251ef20620c50296ae2fbdba50e6fd4b063df14"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
