# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7a28a20e1fb978c21f2ae33d0c03f706e2765eceab55bafafd259f9f0919a65f
# content:  sha256:f2df9e4a950ac5ddb3f7cb35cd7ee0bb3a3f776b36e9ebc6fe56d47399362a1f
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f1a411b0a8912e91c9ee69f254b87830ce582141e82edc1a79b9c5a9f0805734"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
