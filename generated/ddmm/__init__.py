# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:057cc9790da123f52ca020599f1728417cbe7c07130f6111c274765e57a42251
# content:  sha256:f59dbfd2f37ccb40898c64aec124535a40d64ff225961cbfc7b4aaa9f9741ced
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7136ae85383fcf57c8b1f0495d4406dd42e70b58e1bf10d3d4d33b7b92f3b849"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
