# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:26ca3c6e0ffc8742582098ca0034131f4313ace6da219b9a8b9bc0c1efd2f2c5
# content:  sha256:0047a2fdd354696adf8577320516a693a1fb35092c71ddb7025a64f2d721d657
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e6ec8163a84e134712a264cac1d439d389b441132f5e4f77442e57b0bdb4c79e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
