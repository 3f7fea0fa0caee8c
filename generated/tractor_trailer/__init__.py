# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b21f77796516aba79df1a08610f3bee1a3ac566f854f25b59804a644cf5743ab
# content:  sha256:b2cfdf3daa20e2a9718db023bcec317ad4632f052cc93de87574c4acf3cc3054
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "861b0b56932d2c809b1319b33396681f743a47a1f586be24f3f0a57d9a4c5d8e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
