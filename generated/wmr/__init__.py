# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:66a18b4691c380c2f8bdda2aaa962cfbbe8ea8497ed793fc2dc82b512fb4f7b7
# content:  sha256:2c65ea2e42df25145cefcd57d9919f34c7c1ade01b213ae910168315f754d639
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "3cf99567434367801e26f2105633b54294d3911c05a3006c5726f7d964061594"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
