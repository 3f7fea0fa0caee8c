# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:98945d8b6ae5cc69ba53bdd254a7e0fca06f2f6474927e9f81e5d09a35173208
# content:  sha256:50ed44cfacf31c3aa00bf90bc1e5e5b3ac66461929a2c5bdefdc982f4f6aa325
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9f6ff9c299ceda16d3e585422c9d487e87cfba57ec24d575b98c378056fd77b2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
