# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:77e7de83bd296d9c6f881b8c244261c3dd44863eb74330efaf63b49f5af9573e
# content:  sha256:bbafdd6135a40685a0bedd60de1c9ce57cbd82ff5a02f0c80cf757e84dc39120
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d5cc19963d6fc6ea77b41cd825dd32c7aae123efa220a0df7911d3307d2d0008"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
