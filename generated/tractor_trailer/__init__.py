# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:85bfd3d4143d136f95e1b86fb040454c0424228b03b1e146a5151ad17b7a9fc8
# content:  sha256:b6a595cd634d7390db83da0d1c0651ad5e22dc6246cbc96e1c318abf6adf080b
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "832141d648a36e93c60f8644577896317fc31eed83c3c6c0c774c32ab466b7e5"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
