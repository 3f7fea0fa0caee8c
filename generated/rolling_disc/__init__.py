# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1fed34ffb6c623e3d269a3a1ba5acc1dc585468221b6e5140853fdd730ab524b
# content:  sha256:8bb523fc824719beef2ede1c91004b79e251ea75c8994ae6a169e7810364e10e
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f21cf49a19bc97949fe0780e16e0ada5837386864914e4930f8dccd2c65e50e3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
