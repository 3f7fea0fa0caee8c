# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e2fd78a240306afcf43fba15a651ae5e009594b677c4cbb1744d86ad738d668b
# content:  sha256:8434f33b76a50ec6c07c7415dd5edfe82148e37e5aa5cc85c147c611d6bd69cf
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "43725728b3f200c8879aca9ca3455e395cd455b8d4536c4933ee2e4e8b92f883"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
