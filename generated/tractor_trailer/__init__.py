# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d103d8197d38f34526111742c0f629c2ed6c1fe82f3efe684015e183948c2135
# content:  sha256:fbd0097ea5af199578596392ae132f756d83295855d9ac2d118f6a10fd133d2b
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "814181688e80b408088324be45ba1c197f26ddf7a8a6c20cfa51a7c9ba30ba50"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
