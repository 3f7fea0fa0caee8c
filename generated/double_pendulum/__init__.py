# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:29891bf7c7f90d960d50468bb0e01d3d688450774588a9a36a9b663387dce7de
# content:  sha256:f9f73b2d2f30cf4fab216259fda7501a6f9d5f84f350e6695a3dec49e902f3e2
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "d534d5fcc9df8ef174c4569684b3ced4d3dc560013385328f5cb4e9a5d690596"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
