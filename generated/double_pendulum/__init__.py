# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:310964b03dc396b9a39eb011e5f992894b386bf1eaea9d8f77eb0f4623ec65cf
# content:  sha256:91c8e2cd40c39cf029fbd9086d95ffcea0361d9ccde99fc6db5531f2978bc3a1
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "13be3f5913a081682f250e7a6fe85bfafad8874642cd4223f90cb5e8d1d50ec4"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
