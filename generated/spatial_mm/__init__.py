# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ee9fed1b28ae1f0a6eb207b9dbeb6f74cf8857cbac05fc17124c05a08b20f50a
# content:  sha256:3f82c2e657ff6bbe269ffad408973dc60a59a50ee894e4d19e89cd5404fa68f6
"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "45a7dae24ed5e202a61c46a17c78735c0f174d6d815b79ec899630daa70bc160"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
