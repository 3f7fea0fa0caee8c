# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:617b13af5fb0728c4b1840eb74266f95b024bb0b85fbc2d63a53a609e2ca4dc7
# content:  sha256:f0ca0537aae57f591018fa3d34315dc087d6283cab38e42641d4c71fc2359781
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "fb65927634322f3e08321b9c0bcb946102392e3f8ba2b78dcd9ea05a3b7ab4ae"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
