# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:9eaf934030be5beb632c8015c32daf13677eccd7f580b59d1aec7e742ab7328e
# content:  sha256:f42d324dfdd0f3638fa38c7b90ea1f50eda16c48c0f169244ca62ba43ce73995
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c6a67028cb19a2b65d36dc8844868afb0b722e8f400e18966a3261ad359baa47"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
