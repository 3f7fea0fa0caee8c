# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f50bf74df959a40a0516d8d1fc307bee2851244a4e20b5244cea007b06749712
# content:  sha256:be6b7d8a8b64b3f8ba232c67f8ebe8fbe7106fa9da9c80afafdc64e8513de442
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "290b591388714435348e0e301b4dfa0735b61242175eccfd4f0bba6a9c491e9a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
