# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a37be03ec0d72edd7dd067e20ed869ed1d9b7edfcb806abeca8e6171fd5abe10
# content:  sha256:b3aec2eb13b01deb730155f8f5a3db3d92b0a2ccdbaa91297bfee674bcd58aad
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4c7dca9c96d51b6cee7f271a21bdda908d5c5a174f94c64b45bd43c2c12d1e31"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
