# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:33ffcf788823cf8be68a8ac3279bc9c5d81eb49f6a2557c53f31f0c03ec70810
# content:  sha256:873421c8b630f448389afb909a43095e8bef977176619e8f36f5435f80d0c6a1
"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e03f0d2efa3e6ec8bdb568cc883fc2102c9c85146e6e77e47ee8eb3a2f139dca"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
