# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:167afb86adfa53ffc3fdb066b0d931efc2c62edd63081b46e13c874f30a63d22
# content:  sha256:ff8194fa9e35dcb69320cffdcc754bd86a73bff683f42f9453d47db1f7dbc619
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "19f3e79e7edc2e6f66623d071da0cb80c669129e019c9d982b1f0ad5eaff66b6"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
