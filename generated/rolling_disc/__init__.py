# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:9ef04fc9c866384800e44fc2e5ec98a58b7341309366c316a02f57f31ca07c55
# content:  sha256:6c6e0939f69951ce94b501879ea608231eb54c621e3dfb2c58a41b6657e36dd0
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "185c5ab11d82794f70b23f1f7a69adeae164058610552fbd350164f3ceff40a1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
