# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3a64bf30aa32cfb6ef3f19245ef67160c4bd7b968cdac96b493e70a505fd7905
# content:  sha256:2af7c657cfff25ffb0c31608802b74afcc44b078a2a426831f0cb01badf0ac39
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "597094bf0885a839cf7711261885cc21b157d971e8baad7fe4db5007b4479acf"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
