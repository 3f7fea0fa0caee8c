# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1e61d0b2ef62f3b15e7ea9fa418b2c4749e20064c4ea18644c6b93a6a5aee073
# content:  sha256:55ec1121d0520dffed7b28c717e5bb333890e61ba04ad23063641c0f0ae2040d
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d2fdc9ca24bf0680b8067dddf4a543d6f339cdab0cb895ef75b8918a2c275ac4"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
