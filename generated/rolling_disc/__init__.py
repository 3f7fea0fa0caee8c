# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f2cbdf8f71edf3e1eca5474bc2fc97ba3fb5723a75aab90959d4e507b82473a1
# content:  sha256:81f338b9a3a4a3266d4089c475144aed042fa974a43b4347a2c32dde26e717f4
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "8e88226d5a869be801e6ca03e6acdbb0dfbbe206a68d16586e7871cc1dfa62aa"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
