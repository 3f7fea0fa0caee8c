# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:448966a3f79c06485d4f0a7bfa097f27081be3e8f043c037ce7ae43871bbd58d
# content:  sha256:bd9b0fe09452b0f2e7c028464c15725452358132a2167e83df4d01ffb93df10c
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e04fdf99c7932910c66bafd4d7e3b8963fd87a2ccc77799a8f7dc7e862e58aef"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
