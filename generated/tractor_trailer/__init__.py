# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ebc59f91aa5e08c8af23830f66cf482d0bce379d3f736fd4b1d8eaf75707e4cc
# content:  sha256:09b1eea67785200fcd08374c8b6d8e0094aa5f3d6b914444df8546df210ea79d
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9b85059fdc247a88815172aa08b089a5661eb2c70204f6e343a1e79ec63880ea"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
