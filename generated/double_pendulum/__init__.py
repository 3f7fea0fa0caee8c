# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ed4d15f165614c69981da873f377332f802e68296d737955c8c64f179d70127c
# content:  sha256:b04e32bcc4c7baf179f5fe5234876a7826be3d0e7d2ef34fc2c1f8f6332634a8
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0f2d897aadd49f8083f56119ab1ac54d293badfa0862c0d59a967be510cbc13b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
