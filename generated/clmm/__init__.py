# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2664a338c9a1f91b1ea3695898dc871d31e1c06a84687d18c4cc90ca796d75f1
# content:  sha256:344c362c1b8dc3530d96fb73a310138f602b7fe5de09361fc3fc4df4b5a580ff
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2dd832fdc8e33ba90f25955624091d0561769a57ec44212fc15d61e5e3c9b306"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
