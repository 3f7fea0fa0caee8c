# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:05137e06ad469cd0cd4950b0262e98b09b1ffa15fa44294b1011f5bc3f9475f9
# content:  sha256:42840b22a7c99b63a6667daabd3c03e2fc0df57d18dca49b4c456bafd0c8e680
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "147329ea4e7c799ec48b0e5597182f70cbf7ca1f79c2ec260626e35edc1fcaa1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
