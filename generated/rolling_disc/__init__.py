# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2ca696c6f31ce328485e0f89f5b8fa4c42370c81985507040203faf98c1c9df0
# content:  sha256:f18bedea5af14626048ae4494ad83445db4159343d97f01fbac566aa4d5870d3
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "1bbf335c3badfee3b107b86ed4e6965f36cff525458de4d81dc159ae120d2dbe"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
