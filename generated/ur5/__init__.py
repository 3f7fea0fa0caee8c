# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6ab25631ca9e042cd485d9971c65d9a1b42214ed1b55219da72e2bd8f1002cd3
# content:  sha256:1d98f6e6ee31e55ac44ff3da4d77f564fe225e57d8c5b8ab88a1835307142122
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4abde2a003330b3e909c8f7c86267a3c6760e73876f41104ee084cd70e745393"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
