# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d070a302e08f3ce7a06baad4e7a3cbf3006ea73cecfc3cd77953a52d28041e05
# content:  sha256:b69e6a1929dc1400ff8ccaa582cf5c340e2898a949073c7c78abe18974b1d381
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2ac1dc576528cde130c0cfa156f5c8b4a1872d30afaf69c1ff1b515406a7b778"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
