# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8f1749f30921ded916bd18bf47fe40539bf521e8e72963766c76e9a79277a064
# content:  sha256:65d0d849fb738a810468a8b72403c70c3e31f5b87bbc264b3d7d4e5a546983cd
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "5006d235b8fd8feca5c4263f35a2cd03a05b9cf2760e3e7927084370cbbdc642"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
