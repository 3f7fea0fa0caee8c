# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b1dc69c89c60aa0bfafaa8207ad8cf45a1f819c0847e08586330373e7baaf36b
# content:  sha256:4385f5ba4c7a68a9da0d301e940a7a9f76d0aef74a774f03399ce24d8b224c7f
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7080f1fac1731c7b793d794c164ab5fff21448ecf5a7f545bbd595540a350fe0"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
