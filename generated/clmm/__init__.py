# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:656b5f250ba18c167c6237d46d51f3d12c6083eda885542acf9c7cca24061bef
# content:  sha256:6d0a6e9597dc6f29162700a57842bf78960f779b3b3f6807a25e8c443d9dab8a
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9bba9e321812f5b1f21d65463f0185022531b180fd56328e60949fe4b9d7f62b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
