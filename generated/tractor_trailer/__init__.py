# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:11c3bd3ca7449a5da57ceec1b82a2cad0c9c092afcac4c3233a012f1d754791d
# content:  sha256:8d9ee67dd3d1d0bba394f3be45486dc94e704b97d62cca00f16ee9bb9a982e6d
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e16d25e8a46eb2427fec9c19001b4ea9929b9bb2500336e3b06740cfb11214f0"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
