# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d92dda8cdda072f1a1ebef855dc0d37a9efd2cc13ee0fb597c441b00ffaab793
# content:  sha256:bd718da1a2d696f3a2e19772b915e6c4719b09a672cab606a61c90d991f22b35
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d9b90677cefb98b34c434940de375cdd1a9e5b6094c7378951e9320085560a96"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
