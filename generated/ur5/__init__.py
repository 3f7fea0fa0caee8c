# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e55d3b02350691317f590080d1023a52f6a94f5cd4fd1d123e60b5da9f6f293c
# content:  sha256:435f65f19a768cdb4bda53b2a9ba37e4d99412c27a36e02983d1f5e72538a8f7
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "cf063bdf3b7eeb235fac3aa90e94e792bd26f55f191d4b123de1fe1d15057684"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
