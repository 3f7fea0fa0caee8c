# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2da33229fed631445fdd01ba613ad4aae16cd0bdfe4d13fd26f6d5beb06f7078
# content:  sha256:0b99ce4cc13f2d24a27ef98466a36e05d3797e9adc9bd299bebdf25d3ec44eac
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7963e3e8f4edb28952e1da3bbe24e45746aea937d09dcfe0e40d7ae871445388"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
