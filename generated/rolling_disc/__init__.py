# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:44a8055dbd77c19a1c2b4b60517437036c6d090044fd6a9c0e428fc3a299a437
# content:  sha256:972b957412bdb19bbcb25cfeec4ca262a8cded13fde054f08342b9a4223ef8bc
"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ee9aa52a4f20ab6c9762dd7c3d8a2438b7ef291e4b28fbda1e716aab317e2134"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
