# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f87b55b07520a41c80245656be9a40dbfbea5cfbb58de69ede15e9b9172677d8
# content:  sha256:10070d6773db7728c76b74ea536b94a89e919a28a3f957d2f31ddfa23a12e059
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1185e7db05ef3a7bdef6b9f767b16b41fa43fe31f48438b10caab5296fe6aa5e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
