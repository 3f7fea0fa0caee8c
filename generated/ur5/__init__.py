# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ef830ed4e8b01d973455ada5b4696e59e8648b5015d245c18147007ee4becc04
# content:  sha256:3026a2a7128e2a1964d3551c096db660719650fe90e1c6e63d2e6857139e75ee
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "38f31e13341e2a988b29b15dd2c8ce76fed9762a09f34b8fa24396c9cedcd11f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
