# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:9fbce90cb72cd72bedcb1ba96b134f8dc7c5541c3d28cc292ef6fa560d9475ea
# content:  sha256:215a2fabf12093a165ac60d2e6d066ee47ff387516bbc544fdff362c0d1516f9
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "eac74ca3a8bd0677642171b1df858f37c4906a16af0de70b043ba4186f26d81b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
