# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d89f582d2df1112d3549c127795f670491e09f526f34e6394305d472c84b28ef
# content:  sha256:bf0ce85b1679d8abd3ab37c764a9b07ea15cdad2bb2d4408da9a8f2414171e7d
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1b651dbf587fc347f7f9537d38a4dfb250149d5e0e5083d218157b5b392b6042"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
