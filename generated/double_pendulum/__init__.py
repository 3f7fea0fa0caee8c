# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0044d7d8ee9832f614608d56fe6fecb30afa8a1460404c459a3e2799e3f79b07
# content:  sha256:09dbffcead1b2e9fbbdff2d05ec482000e9558d888bfe64c11282938689453b9
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "6d7f9aa6dd7aef4df01160589dc5143da840dcde1eeef5a4b2354b5abaf23380"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
