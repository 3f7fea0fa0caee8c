# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:80d8e55573d2586998c8ae235a9091187b0dd89bb66058e2fe622c1d6070ea7b
# content:  sha256:6552657509d74f9efef13ed5de0b3cef0563a5fe0d70aec9fec4d3ba1dbec0e7
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "daaf66d7e14bca87df9f4d6d05385ed30a7ec1a6727f0414becea9ba56f8128c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
