# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4926921948f845d98792632c8621cab97686b69cc214e8c91a234b184b917bf9
# content:  sha256:fba88cd4b8dbbdc3fa6c20b0deb8b43049a87e6fc23007ebaa739f06ecf778a9
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2f2640e9cd6c6b8d578fa1b2f89e0afef3b30ba2a1e695b995f5c7f4c0d4159c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
