# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:bc275b9aca2afa7e9b6ab86d7935abdcb049a046d4d5b6f7d8d97138e4c0ee4a
# content:  sha256:feb5333714f218e3b5c60a43130b403f6010921cda5a879f50844d85e49ea3ef
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "6ed28add197f64a2b399f05e73a0ca40a67d2aa7f8f2ff181c288b416ed142a6"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
