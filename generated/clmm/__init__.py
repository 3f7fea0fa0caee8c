# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7332375a586b981f4ddabd02ba22357a83e8a981f2def4d9a6089b031a3e3af0
# content:  sha256:9b3e61ccc381c8fabb6e2560390e0f32d5e2168f48e984730d24a7b9c8e6caad
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "b03da7a7c345d9982630bafafe2f65830fa28fe260eb42f40ec09f0ef1d0ee7e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
