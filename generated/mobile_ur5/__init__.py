# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:801a9f3983f16abf64bd11c75b0ec587cdfae94417abd5d5e03fcdb32e2dda2a
# content:  sha256:9a1761a31fd6321aad1882f5c09b717065eaf9c2871f2509d7a54eb1bc894c71
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "55deba1a017e562bc1185423382ab9f996e2672cd48b7e011ef72eba06cc5d5f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
