# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d01dfad7ea2d95d3445bd7b64a67c8ea2812c81728e8f969af7a4a9a5f549119
# content:  sha256:93169d364888f523c9af8a19caf96e0f5a02e44b3109925e03b04d5a7fb21064
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "75ecbba367525bd5ca518524f1868983e7752da5cb1ea658f982ffdc948f3c8d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
