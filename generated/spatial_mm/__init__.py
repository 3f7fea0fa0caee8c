# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d976813ab7e32dc0b9e0a7d2ba11f06492affdda42e42fb21f8e472b74d2dc4e
# content:  sha256:524654aa4850414edd4d0373b8fa80b8b325c4957790351857e1999b6b615d33
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7606f714b85e7d845e46e5cf625976fd56c59a2710a834bbaac5ba074bcf7438"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
