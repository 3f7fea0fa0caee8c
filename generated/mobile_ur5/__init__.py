# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f6af95fbba7aef21d6536cbe7204074be687ac1ed44937b885de31a21d1f3394
# content:  sha256:46c186f21781f6839166f262a19a6e9d4d2eebde46fed0310006a2861beb0311
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5de3d5b4bef3238ab401c6d4df1e8fc9d1b93f4a89086d20607a75fd3a67abb1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
