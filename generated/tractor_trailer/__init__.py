# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:603f042e617f5bf2e9751e3912acce623ef42d16d7993bbe7c0edfecc0ac0ddf
# content:  sha256:7e56f2d7bfa8ad73d4a443a6fb2f6673d1fd8b922b4c941a1bcc37c3bb46251f
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "abd53812e8030c1ce2b9283db78c4d76423bd04b5071493bbef21eb2f85da382"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
