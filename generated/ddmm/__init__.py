# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1f260196d8e80e7c9a1515683f507095af33e48493b95431514782cbac7e6d28
# content:  sha256:8a938991b6bc252eb10ad8915534d0bb53a3a014ce41000cba8bbfe55c541732
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "42ec46be582183d05b3ff26a0669d5c35e642a2372628f729f011b8cfe9bdcef"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
