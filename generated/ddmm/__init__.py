# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1bbc9ba9663fabbdd9b7a2b3c1e92b85f765bd3054e20afeb2e14bb48cf9f0d0
# content:  sha256:636a5e32620c9227b53d12fda032bf402a705c311f290272f45bf51ce9e7b6f8
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "866579f4987b4a0535e3a57e802acb2377ff253dee7a7b86d94d758e611b9473"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
