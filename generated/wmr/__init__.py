# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e3c7d8e5a2d40f61c49fd080e1ff94cd0e41037a3618715ec1d780bbe586dd6b
# content:  sha256:fabbb08e568356c65ec6c7d8005e5fd20111aeb91495d996b5c437f1c3b2633f
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4eba6339b2a02a2c912a0779b9d74efc2161cde07008ab1975d17453ba24d0c2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
