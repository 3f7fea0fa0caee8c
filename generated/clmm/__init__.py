# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:bd09a9762c53f72d390cc1c4acb4bbae0faddd0e390b3bdd378acfcf3b64ea1a
# content:  sha256:b68b3da9a06a98257616a1a2dfcbce83572d9e6431af95ea3052209ec257b015
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "7697fd0ce2f0449bbe24ff53764c3e4621add225e0b772a02ecabb3f1838118a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
