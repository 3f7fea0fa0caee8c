# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:fb3b4e44f1b0cbebe637c3e4f71f17c52e83b59da54163901c2eadcfade04983
# content:  sha256:91fb1030a3c02794e9b30348f31fa542171ec3cf6206df7bdfda484eab906f71
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f0e6c59d87cef03530aa76dfa837e71a40f580af6dc1d8d2389978cb38b9cd85"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
