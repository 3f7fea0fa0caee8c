# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5a57289e74945674513e63a801f4a1f8f29c2d35c7014c84af446500deaab7cf
# content:  sha256:6eb8a146bc1cbd8737daf06cc16554d79ed734a57b46bf4df245515dd1bd86f4
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4c442c537ce088535a4690016a8685dd230a4c774aa80ac1d2c92b4b2fa9b9e2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
