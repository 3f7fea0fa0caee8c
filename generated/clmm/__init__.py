# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8b28c0b0d19419ee13fecaab77ce8098db55120d996c574e4477b16caa12faa1
# content:  sha256:d292d0283f94b08fa6137ad7d9b71c04398567b4d5570a810ff724d67e8cb230
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c943d36df5c44db2e01d10fe2c60cc2882934fedda0ab51714c744be21a0b151"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
