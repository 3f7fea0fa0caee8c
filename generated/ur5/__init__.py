# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:71b9751d35712f9d778699ee94f5e512d65d6c90025c29907d96a7ca7fff152a
# content:  sha256:3874383db7a8dd553351b8feaaab21bfd395db8aac6f330ce8b501bd09caaf55
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "8958b04491c9f26624ace8bd37fefb13cb978f6df6cac6ea8f7b4374cde4a22b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
