# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3b9340a867bee39ae5bf5e21a8034168c112b94b3768d55bf60491cb0f498c40
# content:  sha256:49a1c8221ea52de62f7a126b78eb960750c545c969b70be91e6398900053aec6
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "da577cfcae4f73893899cd068f463228cbdfa2d921fd090c567485f588a68eb3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
