# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:fe568f996166a6dd20d1d9a2dafef2edb8cc49aa9b721e0d16f3501ade8a401e
# content:  sha256:fed957c3d49e83e866dddeed6d4f26056923cac25426703be063c0a362c44d7a
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "fe3b7e8da2e0e54d620d2b39226bce2097499e19204bbf246f9d410c7133acda"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
