# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2ea7754de1e2f5aaec1f8f05ae529d1dda2fb52b08509cd06ba8fa2d4db26d77
# content:  sha256:d06eca29fbe69710070509249d1223728061f8d7a90f44c1dfed3e09f45a7fe2
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "b79df0c2c6815cb2abe7bf497d0c8f1fe84fc176dc93d8f07592bd7f8ed479e2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
