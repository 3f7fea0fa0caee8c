# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d6c81632b3f9b734ee08660c888a7dcebb6c41e899b5bc74fd5fa3e8057be804
# content:  sha256:710c2381846926772c6a5a7357d74a2a2f2a0193a47f9f02d82ad83441b8311f
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "518e0af37eb7f1d09bb1a0f61959a02929de58d54f878fcde7841f1ff7dcda66"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
