# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7b629d47158c06bdd74960cb29cee65b2e38ec7c30df3fca849b7e6f7e93d3ed
# content:  sha256:1bdf07088feb358942697a21d98dfdf4bdde1a746ef2e8df0bcd97d894a2d18d
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f92ad7d5800dc08b35e4ece7286e529547f636dd58356c76dab7aed6571b726a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
