# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:953e196bfbcb026a77f191c09b648ae74cac7f6ef0c8200fe4be8618bc082d5b
# content:  sha256:1fb32ffbef02674ae668ecf63cf282da23204c22dea0fc10f52a074e28034e69
"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9256acd09ff0c6f8ff78715bddf28a7e13f95d37e0ddedfd712ebc0dc1edaf9e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
