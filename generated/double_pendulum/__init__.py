# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b6cee5dee6382a71f517f6df5aa88ab78d51d1b217938774fc0b89a861f96dbf
# content:  sha256:d8640800c4f116324a3578e596766cc93d79a0f02afa11cf26c4533290a7d6a8
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "3319aaca22f6a01f62cbc36c328d593eb50f932394c73636e4609335377bd018"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
