# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b63b82841b395c4fa8bb4de107f6938cdbe55d877a93da914ef5a1a6b132b37e
# content:  sha256:86350caa361f48c7bbdbb77daccdd3a5c272c0f357cf4970d5bc353b5b41ccd0
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ba51a0766a925a6053303062c7dba8e2c25c92f69e8c1cd9cf0def3f4da4e813"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
