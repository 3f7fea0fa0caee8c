# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:fe7363d5a12137224095ce1ec0a49b74042241ff6f21d5ceb4825e5ee765d348
# content:  sha256:8b9852b2d39862038bb5a5cebe9ce51c7a60462ef267f6bd0255bc4dd2961d22
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7d6db58cab0ca5e4fac5beb82f0eba2b476c6bbfb23c7d4bbca94eaf00cf8fa3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
