# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:79ddd3c4ca2654a8061bdb56c2e535cdf3ea08ee67a3f98b0fb8a7d5f4ce4471
# content:  sha256:90868c907d4259eaea2165d54922cbb7df53b59948473ab50332ec92d926225f
"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d337434526ef366664b37e58b5f364bc5aeaafc5a7d1ea7a61039bf2654cabd4"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
