# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e53810fcf9082c82362b6e4e6a9adca98ea2b153c51db84e803ae52e6a795068
# content:  sha256:dfbf288c0c8db92aa6c9af6eda17db35a774d813037305ad0171eb25610eee13
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "3272f6bb7c8ff84f0f9f4697f213fb7e52047391ad89718acbfbb8473f1899bf"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
