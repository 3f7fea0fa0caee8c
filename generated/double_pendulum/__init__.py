# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:233fd45a805aaf25d0df5ede9cd75bf7e40f9c2cec0bfc4700835ab399e2f46d
# content:  sha256:b209a8b43310087ae4e30fa9e69c5f028122b877cdc81badc29070541b50076f
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4d5826c3ca4a4bc6ff9fa70437c01968e9ae7eccab7f136f9e1cb72123a85107"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
