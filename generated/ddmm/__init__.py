# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:16db95e9a35c96f0f8677910fedb462cd6e5c360cb618a3b4574968459467265
# content:  sha256:831ecd4f24e6ea5837407464efc6e1543b912b1e18b9c98ba353b0d58356dd65
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "8f9ebee987d50d45c762c884a97f913b0f10c12969082c8c4f97b62618683e74"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
