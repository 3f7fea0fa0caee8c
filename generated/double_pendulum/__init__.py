# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f801635530802ae6b8c13fd581e2b8f4c388fd8907b906ec5ca0f33f7098e55b
# content:  sha256:91ab47d2290d043c5f73a8dc4d18514ff720f7b02509cddeab85796053096bb4
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9b7a966c947d758927c231fe99f1c74e1c3931ec0b7d93a1f1ffa53b8f5d1700"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
