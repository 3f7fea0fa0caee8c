# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5f4fc8b3b3c5da23a26ef4b6c51ab748f3344907c323a7d712ab925d339955b9
# content:  sha256:f1676176ae9553019a4cda7c5f36f59d9b04e601490839ea9cc0ad3434296cf0
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "72476e9defa0895e2367b71f06e70439dbaf2d88948bb6fe28eb03fda86ee548"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
