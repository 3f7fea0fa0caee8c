# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b3fb9710aa4160ae715a5f36f79de5f40ea08346e2c1842a3dcd6732e758e7c7
# content:  sha256:e7d7ed76115b9551abc6c39a56aad2b8d9af8cfc6d6bca6d8ced8a86af3dbf4f
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "baf80b5ce4960b6f9eb21a0f54e244d028e87651a3f4d6e32945a7c84bc3291e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
