# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:85ee9721b98ddad7b3e82366581e21fa50f08cf2ed36155f7c966567f1b556a4
# content:  sha256:52e158755f9fe13bf1e8a3f2613c52a8bfc3f2e1db568c0143151402617bb79c
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1c6f2fc40122b971b99459f7783dd62a21ecac4edffbcabe37df1b8aee9d0432"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
