# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c2360a5437b1b0559b3fefbb034f84b14ccf82de4a7386a54738e0a46fed8129
# content:  sha256:73bb8b5535ceaae4fdfc1963bbbf1cb1e216e920b9e2cdd0da47d20b498c8763
"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f8321e9046dc38ea562fd3eefb8867a7009ff61ef32fe94249fd0392cb7007d5"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
