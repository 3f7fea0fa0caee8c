# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8dec873285e660667696592457f2bfabae40f19c5a5ec75dd2475ca1f5f2da62
# content:  sha256:9008902966a5229e313c88bb61edf1fb957c045558c3801161b5760fac5e7e6f
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2663c641cbcbff96f3fbee8567a8f8e1df977eb975affd1cbc3856fb459604a2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
