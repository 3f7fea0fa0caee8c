# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f2b1cbd608b55c905e946f970dcbb0077ead69b14aa0e41587b3a95795389436
# content:  sha256:342e1c1fbaf0008928f7cdb5b16c82fc3b83ed7d022daf8931a689521e571970
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f8286952341710c8b91437d258dceb325e9e3b75e824659b6a0a1569dc9fe864"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
