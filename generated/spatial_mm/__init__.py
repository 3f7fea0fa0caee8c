# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:599a1583e0fc0c56eb74cecd61ded1ad597802ebc0ccc13253d0b9b75a186d14
# content:  sha256:ce6ceea8431a27c8d2b29786e3f026167f5bd18dd745c16d8dcb0df688296b95
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "35949d34bf6420c027045b24a0f85782cd1aea4727bb85dddfbb03db90ff6a64"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
