# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:faf9308d342448fc7d5b598ac5eb7cefa9c4167dbc6fe41d87580651282bdec8
# content:  sha256:1e8e0fb1f273fdbc8950abf6d1455802d393a5a3d408347d49c788e777609721
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1cc6a087d8956a7fea8f677c9ea07eded927c527a9e416fcfddd5c129b123eef"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
