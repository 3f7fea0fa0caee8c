# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:102d61529ba7c066d6c447040d42315b644c60e9e1e1a90450919dda5825577a
# content:  sha256:772567bf3d3bf9bf48d9e48c0f8a29a39b192f8b1865ecf6fc60deb74004643b
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2d30c9a5e35980863cc7a7c9014e1ffc562ea39cb200c1b173d1d90da70ad348"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
