# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b20a20c25654c69015fb674ba4c2d42a37b57ecd015994925a34406028e332a5
# content:  sha256:d1aa8f7367617549217ae419f3eb9f579941fabdf9271afe79db9876cc920422
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f389539a2a1cb9f36495ead6011029f58d4db0c4bec1fe7186acc7049d5b4ea8"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
