# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e5fd4655afdf0b3f30a7789e81f86bad1c2f46c4b47d52648474a0ebcb5f2500
# content:  sha256:4b5d2c1ba783565336a58a7ef953c69136805c5e8406a6417db49dff96b4ce69
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "978a4707b5e3cd9352656f17243a5d33fa4a101a1b43d10c57038bdd74333cc2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
