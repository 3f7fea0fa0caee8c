# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:61ac8f1400d450be230a02e6556ef88e918959095166dd0366991bc3d2cc1839
# content:  sha256:a4da07354c7557bd70f91e654f9a16b657d3f1726d52e283456a0e63bdad65a2
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "81a5f931b9abab82a048494013d944437d38ba152a127e1458c50ee1c08b596d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
