# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:cad31361a71133857f184c0b0e8d66a86a9acf4f8fd259d7994b160674fab7ea
# content:  sha256:db5ff76a08e6073c6d80727d3f3466c8e9aab235893a7fb02293226df29a76e3
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "573e5f6cee08d66983e4ac9ae0e6168ceafb49d4dc36b63ad95371c18f413cf7"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
