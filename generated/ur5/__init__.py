# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c2008f6bd71da1d4511153fddd3106a42f59417416847d99a969a5c97f95138e
# content:  sha256:1c1e7f31b6c609248aba17fd0ff56f09a900f246d09eacaa800320efd79aba27
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "52a4d3945ccf9e9f240fe212f35b4749440c0e285b255a938b233044e798b9bf"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
