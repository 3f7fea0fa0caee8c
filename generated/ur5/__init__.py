# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:12c245e00c4991dbf11661299cddf1ea55ab117a1607018e5bbf8e804bc1cf36
# content:  sha256:3b3d945b6cc95291a8e191e3f27f60006c5d89b182bd055062fef324724fa1d7
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7fb4d6f58c0844e66b93c64971ea2a810a7aeac56b37480a2adff5ed945de1f2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
