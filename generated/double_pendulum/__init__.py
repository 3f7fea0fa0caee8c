# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8f2300648575f07aaf193ccd2d99ee097b19179fed86ce44d79f04751005a830
# content:  sha256:91f595422485be194b1fe238e703edbadd1fdc283c0690640d2f3f974e32f3ce
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "64d4d5c4c8b58bb2883951912638f49d0b83f495c9e6043c736a36ccd29eca75"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
