# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:522ae9235fc6bb222e7edd1b62dcf97c88f3515018334d6e4757c0ac43c212e3
# content:  sha256:7b4c7c0d057026dbc746a20a66b425aa1f9841c99d4ccc91bb33851be50ec115
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d7dd5a0f4476af53508c666df3634cdf0464ad3e04b1d7edf3cde76ceead0271"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
