# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c21e763079592854573bdba8d3ebe73c38995b69d98274f7367bdbb1c989ec43
# content:  sha256:f2cf627ff374d34edf59953cb10538e2991131c633c33b817fd4d4df6288e353
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9081fe09beebb691d5517c6cf7d314559f5ab5004a8eb95e2752fd141d02c53c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
