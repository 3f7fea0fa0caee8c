# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0f4852091b6c614f3f5b8dfd17ffb6073b4fff6de030244fbe994042cb268ed6
# content:  sha256:1b8b9836c60e8d90d916b5abdcf24465099d89ad1bb32ace2c7392941b806b26
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "eac6b02ef6d9e9ab1d2a1d68fa863fc62395dd309f53efa5cfb830abf2e801dd"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
