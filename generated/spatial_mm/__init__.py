# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:afbd0e4cb57b274c87d00427284860711ef8fd8fd597f90f2408dc5e8944d699
# content:  sha256:885b7a99fd257a505683f503022d03e8e304c469f22ab72ce6c20e7af2b3fb25
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "fbc0c489769bbb8fca434a28441cdf39100772c0cd0b4ee11559bb6c3a3fe9fe"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
