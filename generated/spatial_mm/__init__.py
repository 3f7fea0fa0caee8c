# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:09612f0d497b23c685e4346a6283798aa7cd86a43778bf15716244caf3dd6336
# content:  sha256:28b8f21fba6f41eb317624d38f3935d40dfa6ebad90a3aecf85de134089b3e6a
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "9ad09feac6bcf0edd9f75d81c2863fd1b9beab3ea2d3643db26b2abd45e8b9f5"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
