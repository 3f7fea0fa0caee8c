# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:35f4567ba9d028c18afa40c670a01555e80f6dc31805047d1d02aad1ad097bba
# content:  sha256:884cb76662983d4e287011aa57048713368a182a5ab155d1302ecf5d14d45073
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4d04e2738efc3557d25e8b3e718412c74f51d34e2cded5daa6282e6d2edc3e30"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
