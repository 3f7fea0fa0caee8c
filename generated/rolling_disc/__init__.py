# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:787c4e5fcfc82e2f374862781e176188ea7feb3d809fdaef145eb112bc23e856
# content:  sha256:2178a1f44491b48a3ffd2bede60872ebe570ce150505873cdc35999978ad381d
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "b09d97d3e73c40c2669dcc97e5f0fdd1a2277e27c9a4cbe20180a8983d5f5451"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
