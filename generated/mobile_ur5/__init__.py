# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c8e47fb593d7eb2b234e5d71169c633bdd8c7b4ce32619ce218cdba3b8e391b6
# content:  sha256:b0601e8d11517f0621fdde86084809835081468f3c1ecf37d20110943fcffd89
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a7fecf7a42d501dd31865fb91c0eee13e708e558ef70a1b2d9f5286d57eb2e68"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
