# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:dd8c58b1090d823b690632e47d778c6bb24b394ac3334c32b0d70bc8abf0c755
# content:  sha256:0fd97341d3d195ff8568f4aa863ca68242f28f366a48156472b7386a35dc872b
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "b643c429d48fd93964a64114fa73fa29faefc9ddc76cf16a843cf87beb0f5129"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
