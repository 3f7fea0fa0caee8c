# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7a1c482f1c8e8c8d1eb07f661d3a757019421941ead7dcba9e2e2e9a1860443b
# content:  sha256:cab7521d62f693046d457775a502c6da7daf706edf1ae0263a0ee50fecd33316
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9b91b749ac20d034fec26b2558fbdc7f7372d4bb37861f354f390c3a430d3ab5"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
