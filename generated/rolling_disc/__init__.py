# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:01f67fceb63d67d0e5c95330133573ea4b0fdb860895ff3b2fb781847904febc
# content:  sha256:1008fa283b6bbc79cbbacf828f9317931c870defb69d4003fa4622ce335583af
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "65b72a398eb2a6bc643cb32564c4b8fc28e0abd4d1f6fec8025210825a9d9435"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
