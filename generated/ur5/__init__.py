# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7bd138095ad6b96c6333442c1b4d738ecfb78a9628ddec15108808a4030fa29f
# content:  sha256:860081975d6e0025b5f1a4b12f2aa6ea0a505fa13b3303c6dbfe13219d135a0c
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0750b765124d10b7ae32c4098e9f434396e0231b33eb1de5d1b4711b9c3c0354"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
