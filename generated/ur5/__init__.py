# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4f11a2327c9a476bb8e0f4d40a4f10f6cff6fdf45b5eefbeb9b18ebf70e27b99
# content:  sha256:de51c892800c664baa9fc1ad89f1d30ba10a36becec0be1eda8b3c9b559dbbeb
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0b5df5b962e12f4bbaa82bae6dfc84534faef99f42261633930e4da8d4d11c91"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
