# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:510ada3575a263ca8352aa48ed1db1bfaa92e664b51b91cf298b972817d0a7e3
# content:  sha256:83736e6b22f5454f4ae8e349c62a0c9e7fb52410745dab118789191098a2e3af
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "39e7df147e1100739e73716b290e5879429581fd5bed8c2fdb5d0fa1d18e3bd4"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
