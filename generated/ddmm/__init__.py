# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7e4ae84f819ca8981177af94aef21e2e81a8d74c40a92c1399d3471f3abc761f
# content:  sha256:276cf5f3cbc4b5fa4b09ad6763daaf48b3636ce054dc7f669bc2bb4370a702df
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "64b9a0516129e48348908129553c515238e4b1696c84de683477e312eecf8dfd"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
