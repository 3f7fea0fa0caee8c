# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:35817e8048cd4ed89a5207c2d0ceef295333e70bc845a941b90d0575f060ad83
# content:  sha256:9b4621ff27105586fe8d7c75bec4886bb1a68759f80348d6d305950cce047787
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ac05717384bf2a98ccea6ae9cf1623dd2f23bed667f17ca97dd2dd5a3cd28ba7"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
