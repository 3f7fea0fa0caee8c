# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7d87f79d60738113b78ae2eaccecc76f55d14716685e5c530ffc086844f54d80
# content:  sha256:63bde014ed7b7d15b5e0558d714317b5d6effa9fccf7c2dee798ce45b8eff1ea
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e05f5db8359471333236cf6b3ceff31e38e6de30ea732ec480744459ba60f39b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
