# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5351e8c42916e7fdad9257110d2c51da781f0fcebe7f80461c5ebe5852252ac6
# content:  sha256:de5786e1aa81ea21af5348f9dc9a7db83ad58866c937501b7a92c8059a00e8d3
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d9387fa96f40968e72268a79793dc8d7d67a127018b9388cb41ed405fc1fa367"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
