# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b5aef1288fa468e114c5d29e88a44514f9d506082d3a40a3be43658e5c3a368b
# content:  sha256:ddecb3c4e1b1d1b3f0a7dd6f617262f4a4bf146e5a041106a6396eb598b6b089
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4272a778e918be9ca8fca5e6958d3ee3d8a80c6893298c32ab2a41081844f1fc"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
