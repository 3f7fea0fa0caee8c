# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:301714041aae70e9de0bd1e06ff88bb0dc5add568959e8902367effc18558d61
# content:  sha256:663075befbe52830946c073b1f9da945e711f98349608054af98ba2c3edd1775
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e49f722208285a123a966c7fc3e9deb217fc168e6ce38547ec5e6256ee4c599d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
