# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:013738f1b32b7b4f279ac989da3f3a52183d3e7ad020f3e91a13e4db134e7af6
# content:  sha256:df425e0d881001da0c68d6df7e87adbac99f6e0a024843a35fe2e83ba56788d7
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "88df8cad19ab91721890a32cbcc243886ba3eabd44e985e0b93d2bc3b81a9963"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
