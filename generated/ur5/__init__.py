# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:25f63b095eca2c1cf9816fb23f237c86a1bd93a4d3dc16f1498272ab11f2c3fb
# content:  sha256:522dbdde1a4477c7af0218c3d28758666909febb8f354e668b8227652ce8983b
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "50f5ca334c79fbcb625ac8160dff12fbbcf8d4749045335e4567dece0fa96b56"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
