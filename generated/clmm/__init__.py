# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d95100c726ec6d17395449b7b1ee70893e18b16977ccf4cbcbad2059d4bc98e3
# content:  sha256:9107bd20f6b6dfb4749542d27da6e478cad6cdf25b06c7f681933fc8742d0b09
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "6e1eec6cf1e2a40b348abdfa4bf4dbd8e5198d9c4a1c76b9ddc284253bd84bbe"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
