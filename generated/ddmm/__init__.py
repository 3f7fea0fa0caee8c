# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:59823ffa09e3ffebf47d3a7f761bbb61ad5386eee34ba511e535cd97db92d490
# content:  sha256:eeb19af6c71ec4c27fc566f5c1fa9d639270f3a2e8d43b598df996665039816f
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "365311843c74545b4b24268ecab55c4560177cd29c1327f648e50c83d5d9f76a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
