# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0860c0d17f03cebf42172d8ddaea5a434a6a8a394b27ef9cb92098e49fee823c
# content:  sha256:e136868c49640cc06d25696eaba508f68c8c9ca0303d730ca3833db066e70d7c
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "fe6dd656922dd08395a669993665501720fdc988599491483c308c3286f9960e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
