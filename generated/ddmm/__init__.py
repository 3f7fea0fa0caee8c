# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b258695be3721aeee1fda895944e5da56f3c54fd8c54bfce9a53f82204a3f08c
# content:  sha256:d8ec61513dc00aa0dd93437560e94b4044771c99befb2b32f3160f490ec2d3a3
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5466ba7e9480b80d04317dbdc4801e3f499413c97be68db71597d642db1b0d92"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
