# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:be71a0ac66f1522adbabc07c5640d9318fc05796bc5a9207b66224a55b414b22
# content:  sha256:aefa0452e676c11c87b857672ada307fda1aaeb9b72c082e5a018b8d1c848a16
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "172af237105b6e9a2fad772f4aa86c19d1574e1a0ce1576aae86024f5b96f178"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
