# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:22e2b9f43a82a34c25bfa95f9bb774b6f726a4343c9509b4cc2cb8392b3f3232
# content:  sha256:747e7d18e06f46ab3424a8429cb000743094294a1d314b2f5d696ae5c2284108
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "686910d70499c0026a82c6d10ca91916858c9fceb4d45b7a1141e93ba6910f99"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
