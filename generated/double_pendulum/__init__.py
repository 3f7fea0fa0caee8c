# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:40c1780e6232754a03b713bc370c38a196cf17ca5254cac7776936e92db20f8c
# content:  sha256:11430bc55cb3d3c42d3bd3e1e9b7b66c33afd681526cc82b5b5c082bc9ef01a9
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a1bf0ab25e768020b8f139fc14aab00c8c30eb20e72039da8f5b4c98b7b8f3b6"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
