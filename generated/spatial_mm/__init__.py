# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:99cc9f84d3a9d05626a47b8c969e8d53b9d01e53300af5b104ad726a58e568d8
# content:  sha256:6621d6a4d89c255f1ed3deb32c280c9c7edd3a5245850af36c95491b86b67743
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "dfb612c61b65eb079aaa00d717187d0579e5d525425d9a637160844e95106b24"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
