# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b3bbfee49702a98056441af0d91af9cc1e4396bd4602aea87bdbbf68099cbe6d
# content:  sha256:21d4fee025974d96e98c701a43e0aa84c2e051c291c988611b905bf51b947be6
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7729a0746903edcda48e0e6f91357a5e55a6f7d23b92a483f51a0393ec0c24bb"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
