# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:aeb722b1b8607e54c95caf8ac7fea339950b68c2359f1382fde734f17668d107
# content:  sha256:3d46a9c513c44298f2647b961ab7896d66b666a91e339d9ceae1b4452c6f2bad
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "68f759266b49fa7a25e9f3aaf15936d1289b02db6df5902d29e3c4557a5117a0"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
