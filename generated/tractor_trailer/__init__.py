# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:781313e67cc07cdefd6bd63ca13b12bf860cce62ea89e63fcd0a29f44978cdcb
# content:  sha256:feea92475df7b4cd1b6b0337a93f0d85d51d55d4f7a55bb85c52ab282c157d02
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ac176846cf96d9753a007d1455b324dc02ec1a8bc0d21ec5d37b9ba5ee2d4e49"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
