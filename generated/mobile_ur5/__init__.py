# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:652adc9816f2b8ccfe5e8bf30cca3824b5f0950700b79fba3d1a4fbbd89f982f
# content:  sha256:9248976d571b54d9a0720a113bc05e2151d6c30abdfb2669807d8c087045ff89
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ddee7d9f9a286562a4d86ccd7c63ada2e1158efadfb915d062bc8e598c70c4c8"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
