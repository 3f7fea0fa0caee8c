# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8bceaff0a20d8990a414047ca0312842f5914ed256082654ea483a173decc857
# content:  sha256:edaa1f7c94bb771be77e962e5b1a8985ef33e0520d29be7d9272f784845dbef4
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "788ff3abcae68ac19a8097bdc9c135c7192a0e17ee160b652cc887feaca8aebd"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
