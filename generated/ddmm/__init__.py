# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:81a06e3c50d991f557f7968eefe4b2fabfc69df06f438fecbf50dd8591213167
# content:  sha256:6b6009261564caa15c2644cac5ff303208e92fd0d428ec9ab33d181306761beb
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "b1cf3066e7cae242a638815cf74003a1b437ddfa5077932bc0a2cfb9bb313dfb"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
