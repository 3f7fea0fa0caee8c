# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1ce4a2e017bd1f9f4a791f099b1fc85b7c8aa091b80763095b72d5a2b3c4138c
# content:  sha256:18488bdb99e6f03eeb379e380972b4304ad171c748c1971996fb2f8e6165c5ca
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "929995d8b029883873bb4feba95040b73a859bbeaf7ccefb5fa19a6bb82633fd"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
