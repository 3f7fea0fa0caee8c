# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0cef6c7a6967f14a46419206cfa72516f6cbee5c1af5ab1157a591cc6a0aec0c
# content:  sha256:8f9bdfc3b4746e6af510cf185d07fd10dc51ddf75afdf32fc4ab870472dd3b10
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "32f05432d688b73f9f0b9d71d3a5d016831da8d1a7c7e350ebe044a768bb7230"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
