# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:575e1498bb8f20ddf786171b1e9132099a76de08b6344d91741d885cf540bcee
# content:  sha256:b2c22df65f197f7e49be8931fdba90dba5cd3d82f6cdc3aed23c5779799fe6a1
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1733e127dab66ccbf110aa7f1cf2e244cebbda9af0ef1eeb36961eeb723f98d3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
