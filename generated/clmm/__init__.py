# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ac795732bd71c78355d65f293090804478035fc83753da6b39e9bdf90f772f71
# content:  sha256:a7d3b69675379142fc8f101999c207ecb3bfceef4959dd4c7606a53bb35645e8
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c94f7f48c7c1b7b0afea066198e9c29195f45e89b1b68a286ab43cff4a1bd8f9"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
