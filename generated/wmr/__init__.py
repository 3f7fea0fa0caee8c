# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f590a1a0a48ae642db7c95cab67956022e3bf1b57eeeffd6ad4b3b960bbbb5ca
# content:  sha256:b095c4628cce33dd844ac0b55433eb06d47d1a9138064aea4c834ac92894242e
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d0b1069ae38ecd1d48b294f23d91ff346bb34f59251dd7bccb98c686d56bc5df"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
