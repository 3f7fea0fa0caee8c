# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:82572105e7cebc9fb6c1cd7fcc5bc8edf3daf58fc33db6996e10449ec0d8d469
# content:  sha256:5080c86d9176d260366dd2619db892a7de1b05a4c7074f85c9abadd2c5adbc1f
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "75a0ca5b0c062dc2645f14cb5f35dde5ea6761814a64db5b2c9f73b9205a0cca"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
