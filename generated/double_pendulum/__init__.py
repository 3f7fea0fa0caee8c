# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4f43418a4b8caa4c1f663e2408d6d7929183c5d0b9f8aac1dc6a503dc69910d1
# content:  sha256:d00b810188d247f252b1ad231c82c466763d59d2a3d0b11349cfb3eb89ecb71e
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9f00d671abdcd47d743f9db7224579921af6cb526b1a92db72b01948ecfc9576"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
