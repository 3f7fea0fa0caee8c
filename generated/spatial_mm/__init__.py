# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7df4a8f17c36fa2180768eaa9518fdba8c0147c5d361834c64ebcb786355ef59
# content:  sha256:08756901daf75bed95825a685cbd2bc0b102854d1d7df519ca83a41507220cfd
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "c4a222034b435c563d3aa6e7ecc0b509f3e41df5800fc912fc540cb200594c83"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
