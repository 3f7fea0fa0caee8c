# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6e2094b2af21c2a0bccf182ce875f7b802a156e957be7213552913ce459efa70
# content:  sha256:33d3b6db45073e6273b6d61887bae3d86caadf876bb76d38960165d4b28a71c1
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d266232dea70a85c102603ee19ae2927ac3775cea70ae1aad3e8970290caa84e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
