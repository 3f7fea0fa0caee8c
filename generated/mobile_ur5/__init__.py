# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:db6938f1c424087e47492c83b993c0eb94b294378e3e637eada28487842a9c51
# content:  sha256:e50eea9c2fc0c59e08f90f4d74af48d8b356659f5174015195230650c8d8614d
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "3390046bf4844ae099f5da5309e4a38417f47dae2166d7b63906e992838d6435"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
