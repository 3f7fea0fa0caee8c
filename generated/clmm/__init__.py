# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:44b239787a79ef9ba16ee28a869b47e40c66bbe8b9b7549e42af31489e12f965
# content:  sha256:42d7e0bdfdefd99c1d726576c1d74373db24619345954d9788f7428502ee2feb
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7b5e9010b95d0d7c98e93c23e3fbe33cc934e43db15273c00e5dbf037f2e73a7"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
