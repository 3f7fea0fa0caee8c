# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:00a7c3e12763c33c5c3c8b41a08cfd8842d73affa4805bd735ca09747f10a2ee
# content:  sha256:6c566b715cec37dbb6a298614db51be05675e913f918e20010a1d9f4f5dfa69c
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "098fb227792f9ac973adf0495143d2666082d5138e30c4e2146ecbd71e6e37e4"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
