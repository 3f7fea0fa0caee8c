# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ea84de9a2b67e8c78ee98fe67cb696b0494b03201fcd9f52d3f716e7706d3831
# content:  sha256:a2c21398294666bd93a3fa63586752e129d96c9b7cf9ff1c32f199bcacfc479e
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5c7a95c65f175328f1639c2b5f41742e25e8a482766d839c4bfb9000a3ef578d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
