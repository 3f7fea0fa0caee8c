# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1f445d834c6fcfe3e4a7967f7fe7b9d9a2b9effb0021a3dbbffb427a8b757830
# content:  sha256:9df5a9c710b3adb130643a10a13b5f97d45c6953506ff484607e28cf5b917a64
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ced75ec8b23ea84d2b3b961c7b217fda8dd85354134012527c3e7a8b778a8221"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
