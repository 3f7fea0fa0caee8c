# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f7dba9672a0cbe32472a54eeb89f74a8a9794b7f76e90ea57c11255fde4aae39
# content:  sha256:d7837db256f3671843744fbedd24d00808bf931d7c0903f0330d0e2b23a9ddcb
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1345143b6ba6fa4ca845152d4ad77dce41b2ff6ac1220416ca137810f0809d1a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
