# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d24356ea5baa214924029523c92586643c4f00dcb6a4aa7103dbf85367bb6841
# content:  sha256:a9a787d7041913780fc1b89b96d0d64f565d3e693164ebbef658807f3b8e32cc
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1f652ecb67a611d8197405d2946537a269c4cb7afec3f4b651d0bddfc9201697"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
