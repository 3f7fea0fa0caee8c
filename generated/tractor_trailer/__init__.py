# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:efce78f879763e0d049fdda7ca7756cbd75e1d0284149a1374f928f4bac35f8d
# content:  sha256:5e4d2f61a07e77e4aa4a5d8cfecb6c4dbdead400973d613faad6278893b10983
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "b0aa7c5d0d710daa446902364e2c519500fb5e233d8059bbe1416c9beecf0e5d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
