# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c5aeb31c8abd1cf8c7b22343abae33d7b63c0c658e5407519750043196034941
# content:  sha256:e3f7c225d030201bb84b48dd01344551f1c8e96cd088bfa1e430946632d0f14f
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "005c00dae410f957a50e2d84b510894c52b1156ef4c6acd15a37454d9381b395"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
