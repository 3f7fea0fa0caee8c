# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:aea752b7be9b15bab278eeb8c4b2ae9e5d67669acbb2cbbe66102130f316a9f1
# content:  sha256:6979f05b4d7f451670104ca357019b76835eff96a566ad4f70f13e9ddf7a63fd
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "32b45df7da33ac9c199720b4e8b549de501db00a657c379e6fbd6b739c9c0b3e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
