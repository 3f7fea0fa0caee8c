# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:598c0952cad33526886e97d7f2b5beb6915251c8afb605db1abe312d61a40365
# content:  sha256:acde8896a1a720b82b64306839ae4f8406a25876702ccde2c0bd39b889035382
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "9a101b4b5d353a8f0a1b30389ddd19fcbac0eddf59c26efd1cb057f222131823"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
