# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1861d68b0484d21d24d8676ee4ec84e8d2511a022d0cc2bcd2ac44c6d5b9a9b0
# content:  sha256:dd86bac478ecc0a3901973b89517a97da3da6792d0f3cc03ec895d27f9949fcd
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5d44a821deba0e579bbbc27f1095f76c1412d81e50e11ba4d40fe023fe9f726b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
