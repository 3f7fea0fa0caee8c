# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:13ebc1fea1a36b5a9ab11c364ce1b5eef6673bd29c2852b87f636d35465e81fc
# content:  sha256:fbef30364fd92e72fb7bf8ed7ee633e992e3e19e88972821809e7fc46a914899
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a9bd8946c6095aec667995a06767d1d91de4d40a962f57f7f950c16ae13117b5"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
