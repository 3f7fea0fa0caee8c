# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:17655ccb54328503570e923c3262ec49328178192696414f3a4cd86077b86120
# content:  sha256:6f029b49d568f28b3a7ef18239212c6df342bf96a10d9c13d607a6a1c4f79253
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "dcd42960b958093ffe52089ef9b675cdbb1b41a1a5e3fa01b0e5154c5fa4f5f9"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
