# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:904cb451b4b3aa78ee8d3cdd3f49154a98e12046c1442d261e9c6ffac4c74fc5
# content:  sha256:34f2319d32541773e2c0a2f2e2631c2b8897257ac47eb71389653c101ed63e3d
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7a109e1bd7bbc14e2a219eda5bf964a228dcbd89d5b79f07ae0dfddeb787a44d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
