# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7c38fabfaef1e398ac26bfeb8cd160ef186ed3898dc0d88da5e9efb94a6d9ce0
# content:  sha256:dc410365e4702f1898f828e3345ee73e5531b494ff5892dea19b8deea391ae16
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7724f730154195192c108cc222a816ac85edcf85c0667a8155ba6c6b833cbd5a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
