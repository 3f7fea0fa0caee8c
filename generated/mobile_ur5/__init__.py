# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3d884872080e2802afee66ccce8e3d2cb4225274e8ef8556680f43ba19a531ab
# content:  sha256:3f9b8662e6aba0e0aeefcc6d7d6692a648a864474b373ddc7cba5c10c912cb96
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "11ef7c4b3f4dd65079ed54362dd3753b6efbc7bd451652047224c8ec5f6ff0ff"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
