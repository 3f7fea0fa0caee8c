# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e6ed258d55cb8eb13299489be3f3bded454db0b7e7bd0754aa54f9dea0aa5105
# content:  sha256:40d7d20a8a506df120196ca4d6b25451e9802e95e4371609da07a54474f63bf4
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f61347c01052224218b930749e1cc9ad75527b6905e3d56a8fdc24686cf8292f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
