# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6eab376b724996f0f956366f614624fca4c1804fae8d3d03114a28a4a305c934
# content:  sha256:4954b4c25ed9cd09aa6c70eb3c8613e77681d1b765fa53ca5c4c7bbe4b9634b2
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e28bd4497727326ac8418acc0869632d9b9d77fd50dfea30311976fe792e3690"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
