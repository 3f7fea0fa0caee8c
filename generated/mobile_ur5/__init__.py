# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:83ac97d9e410df3f429f69b9c171da3d50f8094871cf8c2ad89a3fc90cc23fa1
# content:  sha256:bc2993465d361e79b62228c47b2e3c17626f604bbe082e2c6a383f9b5d5b356e
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5fe0153be642c93cb6bce22c2dec1bd6002825247a2c5a92c80f4f6449fbef43"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
