# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6f1e9dcdb05dddbaad37701979c756b4726264cdec13b77976e70250c2b8aebb
# content:  sha256:1562ed191fa57321d7e100da0ee21b30385c6717fe1766e5a778f0a2a49b3e37
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "8166049c3ae547e5740edf247c5925723f7c8f65f1d5cda35e1810476529193a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
