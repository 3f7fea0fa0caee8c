# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ca4a412af7c764901e54a961aea1ce5143d0ec65ee8e87fd99127f539ece76b3
# content:  sha256:5bee54d06318f9462d1222e73f6a19f2232279f92e02b74024a9edc964c00bd8
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "909f482986b08437f058bb6d4bb87ace0a0ecc99e6cca86aec8a47e0d90788b4"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
