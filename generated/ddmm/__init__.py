# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:890b612b1c3cf872c3e732ae1955d7f7d3ffaaba7447ce911250056422a02a13
# content:  sha256:3855bbdf61607efc55533fdd6b753500a006cea9f593bf7f5404c9d463cab257
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1bc935995cc5bd0baf9ac9704a7ff89e2dd5f1ad7500018a40296def59d7b81d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
