# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:cc1041f80fad8deeda2b6f92f84de04d7d025a140301cdcf9d06312aca6a421f
# content:  sha256:31224045c8d0f0fd2984931f9577061069d1173db0adf0206d10343e51afe246
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1da37866ecf717f7349a72c0e4cef401ccb3b5296417b52eed22e1f22af863eb"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
