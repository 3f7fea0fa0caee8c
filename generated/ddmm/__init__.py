# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:068a2394ec59236ae42efec6a7f352e60543d22e93c124cd83d84e5632623d46
# content:  sha256:4feafa9498907b4f71f8a6ad45a8a325b8f98f380550be0d0e4a409eaeb0b2f7
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "184cb7734764c9e69529160bff701d7168846d0ca0b40be3231b92184aad28aa"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
