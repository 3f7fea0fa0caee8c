# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:00ef5b6d4f90b476db1bb06f27f5926482a51c2bbff7f53018f260dcd87fbdf6
# content:  sha256:8be90d7f9bf71dd3011ac36dcc319f016ba549b3c78f6c77f95f9e0016f27117
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0251e3de7b760b46e55378740575ecaaeab866666fdadcdb061e759684fd58dd"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
