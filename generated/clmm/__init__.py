# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3643a7b01e7cd58237fa596cc52c7e77c6a1ff454239b45174b22aa6f979424d
# content:  sha256:f8daa73b2a748e57f26daed363f6e33a27dc269a9a6af4f47133e8a7db9ac8c4
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d883b25e20c9ef039b027f928a3589e0f4719ba4b0e13678e96b0c6c649c79a2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
