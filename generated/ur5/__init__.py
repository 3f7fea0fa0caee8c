# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1aa79da7a89e42cfb2b04c4d4f03665d59bae1be5d6582d4499f4c31deb22103
# content:  sha256:bbe12d5b433d1ee00c81166c16d400aa3c141589dca08aba1eaf02f428dd98ef
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "a30a22278cf37b2a35506f03ae94326df3e55a1af5e9eb56f4e8ef090cb9e90f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
