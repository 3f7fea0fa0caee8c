# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c63b8a0d008a41536f4976ef06525a9c66730115d0471fe548f545960ee4c248
# content:  sha256:bcb58d87e2b5aa63f33eef775a1b8b470cf5d7c865f264da9235350f4462a001
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1682824404aa42169ee6c43901e1b1c8a8d9f8c64503ffe2961707df9ca1a346"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
