# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:48e4a478422979496bea4fd7333590a06d8cde1cffa00ae6264af2f0d3ee0e9d
# content:  sha256:55b112974af67930c5641705901b7886364820a89bad1e73e1044c5bd691e532
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "2f958fe3de535f79e23777c4491ba547108a59bf63e6f46eb34fff76202890da"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
