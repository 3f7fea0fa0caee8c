# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:eadb175f5392c2111238eb434d7e7c6fb53f179a93b213db4a1c735733e2968e
# content:  sha256:b67f73070d446b25047a7164d15a25c0c7cc825a0df626d5c56e1283ee5405cf
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "94ff891e7584659ecc52a33788589b0e385f3d50632c4305a046c53cec8772d3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
