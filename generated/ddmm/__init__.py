# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7c93d8964f080daa3cc080d47fbcbbb230d39aed1ccad4cc365412995bb2ed17
# content:  sha256:b889536896f4cb2446ae3db9089cf2bd222f7f84f1940fd061306a9f97a374dc
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2f5e97f152f4869191d8dcf2d9451a9a83e23e43edf9452e212a2c9493652104"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
