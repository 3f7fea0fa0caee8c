# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c70e1df8f9a9ac5b63f8e5d72317acb4ca71b205707033ab1a0da4c94c264d2e
# content:  sha256:4d87f68aebf5c7d73c20a1069d7dea8d6290f649cebfe0c7a69c5a34ab261f72
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "551472734269adf29119a3b27a5742fe96f26f114963ac18850e620fbf9b3c15"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
