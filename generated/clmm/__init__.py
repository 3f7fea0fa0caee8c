# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:fb4cbf8f2807ad81d52b78611e6e7faf8b7504f2743e39934b74726782891701
# content:  sha256:827e48d546fe7fe7afae32a00bd8bb4e1f202d65283d222a9a21d07f851c43ba
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4f64536c13006d102218d56046e95a56b0a6254552cbd8685c2b10479112deb6"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
