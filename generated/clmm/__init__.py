# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5fdd6460a302fd01f114939f3d5203c7622aba7b20a3947e05fb761c32bda640
# content:  sha256:8ce3ba9c9e06dab3a1c690382d55571872478ec3cc9b21229625363157c3e876
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e72898ef5642bf4496249c8a9490a9f507726b3d5a91e305024f12fc3e9a82c2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
