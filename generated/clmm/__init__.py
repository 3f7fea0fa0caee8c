# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:584eecbce2c1f7492be92826dc3af1ecbffc2e26720f429d92f7a60f85385615
# content:  sha256:9964f10d4612bb28e78af17cc8705948fb73f9b80fbb3ef1b3e8fe1db1cd2b85
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "5dc1f82ce413e8be2c79b21d0f6ec6874ddabc9cd6a9a60fc883e01fd154e598"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
