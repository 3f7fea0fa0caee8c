# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:9fe0376e98be5524f7b34aa763b06fb7e1eea4e3de52124f32e6aa378468b796
# content:  sha256:45f4da1d0b384589e6e4ac54fa0791a4cf79450c4df9d63645b8b5728a4bb84b
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1cd95cc30c27ebe21e5986f4a93296edbd4d42ae90427f2b4c731ff8d75a77c6"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
