# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4c0f5b6888c12e68b37bc2cc9659646de4a29e1b318eaa2210e9242ca151c693
# content:  sha256:c91c825c28f390d1892ab6dc05d40f636a698af506c2417e98b003f6757db477
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d2c482b14a13cc1243da8d5d3a76fd50af97daed775527cf95bd2803520eb19e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
