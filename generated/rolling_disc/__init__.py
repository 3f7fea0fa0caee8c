# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3645102f0d9733da9ddac9a105e699576c81e801d4bad24f90111a2f50263d1f
# content:  sha256:98626d3430ace860e3a0e189912c2d771bb167234794b2752615566a611675ea
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "cea6a1094053ebbdaa0ba97351bc790df0ff5089411895aad0e60e6446ef7012"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
