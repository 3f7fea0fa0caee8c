# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:9efddda5076a342fad0e3059168769b5e78be7b9902246f8da944c1f558a07b0
# content:  sha256:4c2fde7fe07f4edc2995fe252aa66446252aba0b8e27b2a45fb15325e3668a10
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "6d20a168f6cd75f1b77667c8bac2af1de39c23421dbfd15af3512f99db20f10b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
