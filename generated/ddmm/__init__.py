# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e21acaac0c3311217a4c60da45c439efe4bae96eb93109349dc38cf5e5b8038f
# content:  sha256:c08601c1f9920916ba81cc82416abaa84aacad855940ccab7c2001e08429dcbe
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "fd68f91ee331d07d01c8ce9b7dc170d668eed7b48cd568c26bb775a8c6c9fd61"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
