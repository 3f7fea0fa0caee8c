# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f09e113342667f534176432310df217d733ad19dd0db05195d175bfa0fa76e5c
# content:  sha256:5097bfbb78e70faa300dd633a18719f1eeba9c764725fbf50bd7dcbfa0cec788
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "629adcb9f41c5feb0cb165d2e410ee4d23fe8507e9cea0ca2a3322b091eaee65"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
