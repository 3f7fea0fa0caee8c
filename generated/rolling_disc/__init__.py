# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b93f8155e5a1ca5bccb51c96424f8bf5eb6433ca1dfbda5b0afc99f1106a4dd1
# content:  sha256:d5de31b944118d3d83bfe6ab37502e56897b4c465e685f7beeeb11634514e302
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "17011235391377ab9b23c40fb210b39eb2d38a71349a2dffa900ec1f0ca541ca"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
