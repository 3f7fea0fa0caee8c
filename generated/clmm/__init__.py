# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8753edab44cf4460ea4ed5bcdd5815a593a23ab2c5ddfaf98f283d529a470ee5
# content:  sha256:774f016b5571999d1a4319bfdfbcbcb40c132433a8fce0dd9909e33871d90d0d
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "26d793413f79e98b63925becc7d83b543bd5e44de01783193cc87e873e4a2bb9"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
