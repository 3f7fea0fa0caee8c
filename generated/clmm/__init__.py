# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6c0b7e59ad400faba240dd19cf3ce7210b09a51b5c56a2cad93f250bad702a5e
# content:  sha256:eb3e4977bab4dd549147511e72dd0de933885db25e95b82de06718c6d7005868
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "903f38daf4e1fd76044a084c7d61446aa9ad9905746e7d16d50390af8171a0a3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
