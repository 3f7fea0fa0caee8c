# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:173d3c8f099a94a7c89ef990137f570bf35d8457c397c26c49ef4b853e2e1c0e
# content:  sha256:b6ebeae1157ba087fd32febbe6f6e283fb022c15ccb21e7ca5309f8cb42583bb
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "ab19956b995cf9346edfb9b95f64bc4ad9ae7e0213c9196c00d6450d0bad49ca"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
