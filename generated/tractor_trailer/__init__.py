# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:518c45feb4a410932478204deebae130309c91cc6724df80ef26837fae067e96
# content:  sha256:ae54a655b40296a7e0cfdfa3c638a0d719c4196f72aa0ce1831082038c83aafb
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "3d51c9f2e56f971ff7efe4e2755f5603239f7bdea4ffeaf462b7d2dfbbe8044f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
