# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:98ae351786ff541047d0c772bcd58d03de529993e39a75b367f7010ef1406f43
# content:  sha256:0a5da5f6ef577222142ec3397170873c66d4512cf527e30cf72c47a71ddb391a
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "29242bb4593f9a7e647b5090d41ba67a1bb95ec6375e76fdceb6ca72840dee37"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
