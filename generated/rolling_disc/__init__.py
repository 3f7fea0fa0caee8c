# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a9171b3b1338b3ae8b95a184461b21f2d9e0e882c4b44aae0fdc288b6b496f3a
# content:  sha256:a280b0b0ced82abfde4abd1e2058f9cad15594ea7a73b591c741748e0b2b4143
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f6dfc559ab52a2887fad4b08f4fc6826b99f56b943ad453c2ed9261a2d3fe9d9"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
