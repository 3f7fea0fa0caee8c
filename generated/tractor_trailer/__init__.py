# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7a3c4deb8794e7ffde6afde245ae3432aba06548420113c1f8e0926496e67bc0
# content:  sha256:3a69975baf5f272f342c55a027e0264b1f48e68f1347ac511e4136bb4a58b183
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4deece0594a17eb9b3a0b4aeaea3d7e913f2d297597419c7528dc6c9cb2038a4"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
