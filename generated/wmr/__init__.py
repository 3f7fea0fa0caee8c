# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:cf403746d6b69eb3525cab0b3e12bd5c7037b3752d69c46d4bdc5227e952b09e
# content:  sha256:be5f0bd6bdc335c57581ee6522fd9effb298d2227dc3551c248919a09f8fd4e3
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4eeb8844b7db1e1b3ed8feb0aedde2d14473b5d85617f437a38dbabe0af0d1ab"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
