# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:df6c8b73c9c70cc073f4611b74957ae4aab1d73ef5db6aa88e3d3c3e186c56ec
# content:  sha256:496039410bc3254017e9d067ca02de1bbb0e614a38cbf1a93c39e0057fc03cd9
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c5075069ee3453d8ec32486fa28f6e66da45ac5cbdcb9bce45596f31c35ede65"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
