# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:456f3abf17eeb681873657f6778766aa98ec625016f448767cabd85f3ea8f414
# content:  sha256:e205eda147c6bbf204e53b665ce4fa1170162b4e186740b869bccd8198428c3d
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "020f829bd3a43542fe1817226af3ced8e660eae6b9d48ef8b4c302947d94f6cf"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
