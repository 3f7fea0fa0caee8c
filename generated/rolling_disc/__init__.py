# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b4e7253bf9958f222fd353bd6028902872b1baf043f1728012c463f6e4d5c860
# content:  sha256:0bde0b4a13987889f2287fd3e96b58bf2e3ba12c38eb152f4ff588440d121de3
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "a9f2a2f1a5112e5d40c3ad803cdf721077744f403a948c56121eb517d1e18faf"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
