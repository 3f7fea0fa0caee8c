# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8eeabeca18d573be55df8383a4e2079697dd9367ae0bfe365ccf579f72dbecee
# content:  sha256:e69248a6b6f57d525cc3e60317c6937963c459d97954fbd8d2e3a14c1c7f71e7
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1518e5525d17626ce7391794a8dad5a5ce434228226536da53f9f248bd1cf738"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
