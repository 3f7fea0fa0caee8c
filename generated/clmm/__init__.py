# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f0c03ffa27db245f9c073a79fe64e4ccbebd66fdd109cd42ced2f13b253831f6
# content:  sha256:95c76cf9d2cf7a0338001d86816dd181bd1d641223e477a4c9e6ad4611a03bd2
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "386f2f6d79b13d88fcb55e3439ff99220821860fb85f8255f08104bc46d111c1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
