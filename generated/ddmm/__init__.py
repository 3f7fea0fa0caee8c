# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:35bfcbe2e326a8e821f015236c811e68c3d4688a0b6acfbdfd4caedc271738e8
# content:  sha256:7bdfd7daf98f19d72eef819c92079c80f81d14e3c9a16f33970ad5e5b4aa70d3
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "b0a5ae50d9896d4c137c1e05db5c3b4b7ab9f4a52d23f7b82bc6deb42ba369d3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
