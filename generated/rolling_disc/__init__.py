# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:fe7d8ae67d7a58a489b33f50674b416a834cee13d3da6c303925116665f1382d
# content:  sha256:0baa038cfb87be55d663959fa6847c9b65564c8277f39acacade53d493389098
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "977ec8af38a16fbcaf70cb487a752033175cc8dfc0365ebe98d696c364c093a8"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
