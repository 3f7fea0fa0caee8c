# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ebfe583e1a56e483ec09f1400e23f1ba4a1c470bc79b280462d5b2c29a425765
# content:  sha256:ed98aa8fd5ed980a00830685d6876e2611d350ff3549bcef95fa8f252c726293
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f45feb18784b0923fd942411f2276d57caff5aa6c7a4550329c4320661e420fa"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
