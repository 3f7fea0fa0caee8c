# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e74edf717b6dfa19f3016e476479cce641b64884f9f346f4cb79d68d41f7166a
# content:  sha256:64ba1328661ce4a357b1566d9cb558680e8bd7c94723a4b505f14d8d5dc09296
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7704b7baf36242235d081862c9d4a42149259a1925203fd1850e6457e79d3772"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
