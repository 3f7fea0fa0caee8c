# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a010d8bc7ea90621271988483ec7582690f6d4f1d165f2eb568306f3f9568cb7
# content:  sha256:b3114ec5416d6bba803a6f03282a08909922a6818b17a02ec546244f2bd7223a
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "46b6d9041ed4c2bd1788d022a462f8c32805f023679538753a7b0ed08c5efa18"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
