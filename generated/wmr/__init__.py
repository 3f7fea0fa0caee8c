# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:96956078c6b724c09f361be7c573d394b3a68274364ac4b2293639425ccfb347
# content:  sha256:9436bb0ec75f0fb7ee88e1dedfb25e1b43206f0ac3582c0796fa968a4ac9ec31
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "326a6a26bb9b8a19036c4cddf95e3c5c883182c30a6311877b439e7c1c6bffe1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
