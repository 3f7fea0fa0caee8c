# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a3e5d9be5bdb679f4d8c41fed6f7c61a6ee648d5388af70cf07e67e371e8a1fc
# content:  sha256:206339b604ba5a8c6d047700e77d65890d8ec7edd926d04caf11159d9be7c477
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "b2a56d8e0509f8095a6b2aea3ca13f85b2a8dcc983a195eedd302a5a49930cf6"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
