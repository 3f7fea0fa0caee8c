# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:072cd687805244e19211073d554554d45c9fefa9790fb0335dd3c4d865f41167
# content:  sha256:802ecfbb95f5241c6906a02dec54366cc39c3cc30308f8dc4953c6ccc065272d
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "2c16203e361cdc3592936af8662ee61c8990913f11f2b27cd054f74b129fc021"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
