# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d423bd79d1944895fb233eb95925a17ef88ff8012a9259adc4e3085d0e5a1044
# content:  sha256:4f671443862309efc439c0b45a04d5972e235cda14a165f39eea9070c8e70fe7
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "3c8457516a85f9f0c7114e4fe032b366860c7416ba871a77370bb8eca3b3df0b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
