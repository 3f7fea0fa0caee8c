# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f38cbf9bcefd4a9ac2442d965244b42f87f74a387817dacf3a1fbd23556becf8
# content:  sha256:27ce04d43ed3b5e571f43e0250a06a6b55a9da74c5dff8906ec2917c94ce0963
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "da9ad0fcc14c17c20dd95436028be0ded5d2b85c765387b00707fe0a1bb399ec"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
