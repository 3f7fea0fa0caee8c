# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8fe52eabfdb8ff4d69fb0d052e17bb1eaa84ebd9a37360c7744228a9bb555176
# content:  sha256:d9bf630b548984cfb0b96acb5d4f949aff39e6da37bde1603445636320d106bc
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7c062589dfa67376040fde731ab7931892725145386586e9b6ef8aecfe3dfb12"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
