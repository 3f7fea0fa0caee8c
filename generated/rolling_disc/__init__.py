# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c2c7ac56a74dcbc8201b36ac7920c452b5bf3057e7dc503b483d44c786243bf7
# content:  sha256:749ce503c6afe6c2089064b3e8a57a5c0d66dea17035a7b3195083c4b17cf23c
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "378d957e5cba1d94250b6609f3af926170b4610e11edbd6748ec37ffd438d9ab"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
