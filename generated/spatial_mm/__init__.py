# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ae4ea7bc3d976fada9e8a231887db89413353f86a07c5ee7d59e778f4014e3ba
# content:  sha256:f9098c5addfc52d146613c4d4d58c6155df8cfffe0772b9ecfd9ccf92789897a
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "37ebd1f35c15661dd6ccf67d121c33f0c9f8a0288f5659660a30b9cca2b44abe"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
