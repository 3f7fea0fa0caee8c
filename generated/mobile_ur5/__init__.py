# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:74b2f1aa2b91cabf69950167c06ba76e85a94485b0e348a6a8a98991c15b6273
# content:  sha256:1b0bcc5885a0a333488c0e4f39e1104367ab214b5a9eb0b72672a519cc73c25a
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "8d7efcf130e4803bfcdae6fd76b12847a6e0b4250b9a7cd361b486559ae67658"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
