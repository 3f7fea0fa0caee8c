# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ee2b8cd80f75127602149747a63eef2906a4ebfc4eb13e7ea4e38c5bee3922a0
# content:  sha256:d012e90d94cc55a40c926fb2dd69ce64ba0a8aad970845bdfbcf9e429be9dc60
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "6a2f3e169586ff08fa7116ce497e252f983ee5f928a75c94e26c9e4ec334341e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
