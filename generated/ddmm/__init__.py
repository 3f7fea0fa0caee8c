# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:bf544e6cea8fc7f738333756b13a35f7211cb511fe4395300df90d1a472f880d
# content:  sha256:dcc8d42917d29bfd07602f317a0f0531b391041be4bfcc5f48e52e36f3cd0d9a
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7c8721882402a70f65d55f8e97a00a5a91ad879089a9a420cf65f39943085806"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
