# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:41372533ba69a1cdba79d064db3021b666725d9ba2668c2aa1ba5991f9e059f4
# content:  sha256:91c6f82c2ac302a42e427e735510929f06029ec5c5354e24386c0154bed304cc
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ef22b3d38edac9f455cfd54a94d6863ab060021210eab57ce427102667b86da0"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
