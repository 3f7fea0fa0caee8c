# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:17ca4b0033c1f4add16757d678ee4e0d1b6ed1b1452dcda0ed691e62d1c94202
# content:  sha256:1680d759813e00b37d943467e16e346ddfb916c150804947a912732358a229a9
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4928038e7658e1eb4ce0e9ed3089881e58f43cf84e578c157f7be21311afec5b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
