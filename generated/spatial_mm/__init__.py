# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ada5ba7dc99e894c407abfa2f78d9cb2a83744301b1c540593adaf444d620996
# content:  sha256:eb2fd7c6ae612815accaf8649bb647717fb3083e7bab0a76609f64a9d16401d9
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a30443e8ee09419bb7337cb899518cd6cd4609b3de88b33b5d825636c58d8997"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
