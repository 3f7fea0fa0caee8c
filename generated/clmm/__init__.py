# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0dcfaf11de66c1350b8a7960436b841bdadec66338eeda000455fe3c44b06fe4
# content:  sha256:4b17865448b57653536f4a7e0bfd35d09856a3d87246336b1538c108b1b7f00f
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "01f1a1d885f913c9f6093626cd7a4ddecbbb279cf29ce359c50ced5066e97ddf"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
