# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5abdba1c5acd3efa5ec2857c1684a37a0441fa4db134080135b02fb7f96d6d18
# content:  sha256:e78e5c15a6248dff2c2b9cda612aeb153558fa29ca6e95f0d5b6af20d8069012
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "bf259aefb3e53447d9c87a41e0d7535e7ae987e99e810ec109ccaf592d4245f3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
