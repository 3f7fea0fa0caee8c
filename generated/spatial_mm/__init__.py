# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7a14c3a57f0b59443d1dc32cc51b6e22291faf2761c1fb202673b18e309936e5
# content:  sha256:02805924869e2fec178cd08806907cd7c9fc685712fa1ad2e009f5fc228eddce
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "47216bca2d331be34cc0cc710bf1895982a50ab949d661f6646ac0530bd2e455"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
