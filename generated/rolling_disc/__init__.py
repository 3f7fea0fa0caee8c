# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d75a4f3070eebf0d1416c1ec6224c6df540ebecbe3c34c5fd3421a595595042b
# content:  sha256:05ef7a8e3e0822cebe625d5d7bf74d9093de1ee2684ea7dc5c8d9293e2704cdd
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "37fbdb9659fd8b495bbc1aab4700e7cd21a6930e8888c010c1a816f8681f44f8"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
