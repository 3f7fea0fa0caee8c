# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:13d6ad25248a99c6eda6318b52ad018861da7ecc3b14e429c0f4e2fac98d7e6a
# content:  sha256:a875baa7d6f3547b1b1e13b653c4ff343e51e48dca0765576e638e908eac1063
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "3accebfb09c0b67f29f7fd00a5e0412e878572e576d2179f29cd64b6ddc997fa"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
