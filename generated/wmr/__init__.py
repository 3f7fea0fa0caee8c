# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c85c66c8bbbad68355859f6a93053db239a60ac051dfffd2c838a466e3a39107
# content:  sha256:284715a0313e2f617273eec8c40518db4ac1360b0fd736dfbd7c2a4ae4100d19
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "52ca29f608018aa9092fa2fc0af57859c9bb6ba67076d899cd215d588b335a60"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
