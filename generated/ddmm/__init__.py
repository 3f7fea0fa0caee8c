# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:eca8c147037e3c487210546fe7a2fef09fba9b6f70adc66498627f72b5618669
# content:  sha256:deab74ac2e3b21a9a9ff86293d3733acb6a47315e6e3229fa5f0220782356fe0
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "63dd9e6b3bfc3eec3029f8d6b0cacd4b3250b6e9d7ca63f54754fbb99f0a1b39"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
