# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d063c2cd0f0e3107008827de152b1d3bb82864e8ca43187ba28ec7df87d574f0
# content:  sha256:e4d1c1fadd724b9bf58fb059590b0fd7074ceb912666ac34cea1553c98a0c0df
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c40192a918a9fe1b80316abf0bcdc48e5b277e29aba7e6fc283eb0b6ac72e116"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
