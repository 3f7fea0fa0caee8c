# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6d1a794a7a60a8bfb8d7b19cd7d9fcab5132fd50bd5b20e355b125d753d8521c
# content:  sha256:6b1d48fff615e83edc92a7b6385235ff9adb9b5323c8eba43521a8d2116b628d
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "bca3f6977959f98b9896e2dc6510123b6a2ba59b30c9c858b18a8b232f98ea1b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
