# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0afb8816caf3f3ce70226cb088651a32e7a988da92b6bbf3bd548fa90266fe67
# content:  sha256:92db64df3ae627fb0287a3664263cead10c964daf71e1d2ae0ad662080b9a1eb
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a4681ec356c53b754dd624393a8d9d07adcee567a018f8085e253f13ecc5866c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
