# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b8478aa238b2fe08a0d217020fcffa6477f4ccc71f1a90b0660b548315d51422
# content:  sha256:c93ae01c06add4e23bf1df387779ea823a9ec58ae71216771fe35df0bac37ea7
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a0e63e76d33e3e7baae57e13e265d661ac732b2af7ff915cb1b0fccaad559aa5"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
