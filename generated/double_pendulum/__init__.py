# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5c694bf1a9ade910593c84d00f3ed7c666a8e01ffe6365233374da4534c53cc7
# content:  sha256:86376a9528ff5916076f564ad76dfea46ad42df4b4b4b5d765a3db67ed3d754d
"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "628e626c44f6989c7131835e40ce7385eec93a7fdd991fec5ea2ac4d47e8404f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
