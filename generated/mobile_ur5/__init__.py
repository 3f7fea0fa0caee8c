# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ea2cd4db8ef98203eb27c059500e30b19c3390dbbb9f7b787bc357d94945da1a
# content:  sha256:c3aa7056abb5671cd945d3ee9a5f8d7ceb12f0d7fca63bbea93fc686388a17e0
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "14bf1a62124916ead7b320c3bf709fa01685e8fac34b032ea6122b6656525f0a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
