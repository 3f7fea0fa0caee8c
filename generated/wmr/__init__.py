# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6dc9b7898e5d44f0907705b6c2d9646862677eef83219d467bc53775b575e06f
# content:  sha256:1905672bc7ae067a023cd0d5b5609005e667d9541d5fd9a51b65961660b79274
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "8987080a2952cf30b3763c2638d015dc39016bec68138f1592370557fa500cb7"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
