# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:72fd8f5fda9e40c0117c1271d1f045be51e7cc7eafce86047775ac50a5fc00c1
# content:  sha256:ec3d6b1b54b910c91c0f359604521f373d89bfe7c0257482418b62fe00b75b25
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "7f984255e91c0a269dc90b8a8ff60530a020abd83238da3f985b35ee6a1d743a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
