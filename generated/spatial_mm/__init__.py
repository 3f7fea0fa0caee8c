# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:269e28666b75657e44620a9cad449f175465f5e9cb228a7a96d29145b764e268
# content:  sha256:16295517cfea7ad3d306f88547920e5ec9ec1e8872ed6e2ce40bdde20d398637
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "be4f4039a582827ec870bc1fb8dfaf21d46eba501a67850a752906f23ec8a67b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
