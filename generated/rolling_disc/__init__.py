# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:85c01fe194d23bfeeaed554e5aa0852bc565b1de18f44d1dac6f829492abb9f9
# content:  sha256:0b46ad2e766c5f6a4c403d711d9e38a703ad60a9b52336bfe58136d58b63a94b
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "8856cc3b38a6067bdaf9bafbe0e6ddb688c7e5d2970738ae0695db5ce4802ed8"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
