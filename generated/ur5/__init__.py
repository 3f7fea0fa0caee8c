# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b259eac6d40372769efb2b9f922f9abc5915965157498907fcdd1cdea1944ddd
# content:  sha256:3d941136e9f5c4f0a67a04d958a15a668f0728e838253751280223dff9ed5d7f
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "e1c710100cf02faddee229c2ba5aa98cbd02299f661d15cfb9db81bba3de2e30"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
