# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1f3ca8b68e83d1987c2ae10f4152c4ebc9ff62486f7789c1c4fd3b7193183213
# content:  sha256:e9a974393dc23d3c0b58c47b8a4b7265fb536f563611e822f60813348c359507
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "450c25d93efd813cef5443128098e7ed775bbba4e39c138e7cd0a96abd18f306"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
