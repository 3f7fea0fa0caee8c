# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:53b6536c0ccb8ef26e1069d4c65a0232064c0baeecd4a0474d585e74ae43536d
# content:  sha256:a3e5e31fd142888366028682f48230cbefc669d3bdc3006c7be8b399def654a3
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2edb366cd6db324a8c0a8394f5be4be877391a193a8969c576a39bdff9b3509b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
