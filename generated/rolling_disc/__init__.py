# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0bb15e85547f46fa94706f8e15db62fd17f2c4b5176af92c805e78ba118277a7
# content:  sha256:976f1ba74fec75eb22e61fa6b8001494d72c56a0ed5909fcd51159dd40d87c11
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "673783c8d791f8693d4052af1ea5a201388c93a6a0bf87508368acdea0703f88"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
