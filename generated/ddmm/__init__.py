# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:846ef1c5430d3000a4dbda7c8931dd7aff86161264e57e635619ccbe96c6f1b6
# content:  sha256:62f093c216562e102b8abb00bb9b034f60a1b62abf4815c38eda41e12d086f5e
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "65d7b4dfe47d0840207204f4feb755cb71e81163aa7b15e71c5b0a879b42ca8d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
