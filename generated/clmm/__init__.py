# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4ef30b522e07a61886fc0e25c43cb8d96450df6fba70690c46baa39d0c02592b
# content:  sha256:c356e550f781cbafc891ac6a729c79a70c8016d69c37cc51acfde78d552a1e51
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e1e35256e83151f831d7f77295617cff3068483068cd912bc4c03e01a6b6b76f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
