# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e107f00497a892fd8d25f3bcedaba50eef09880af1d76be7dd0bcbda98694921
# content:  sha256:5a877d650ef207585f8ef35653cc87697c13b7932c695f832e82eaa47e2d1011
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e8f84d272cd371c20f2241056a2ef4aecad3743856ecf478816d9c2cd5307c79"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
